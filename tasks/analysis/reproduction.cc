#include "tasks/analysis/reproduction.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "engine/util/quantiles.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// the paper's protocol (Section 4.6 and the lab's hexapod settings, facts.md)
constexpr double kPaperIterations = 15000, kPaperBatch = 128, kPaperInitialBatches = 2;
constexpr double kPaperRuns = 3 * 5 * 10;  // tasks x variants x replications

// how often a run's periodic mechanisms ran: its schedule over its iterations
ScheduleCounts schedule_of(const RunRecord& r) {
  return schedule_counts(r.config.variant_config().loop, r.config.task_period, r.config.iterations);
}

std::string p_text(double p) { return std::isfinite(p) ? format_number(p, 3) : "-"; }

// "a, b, c" of the distinct values of field over the runs
template <typename F>
std::string distinct(const std::vector<RunRecord>& runs, F field) {
  std::set<std::string> values;
  for (const auto& r : runs) values.insert(field(r));
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ", ") + v;
  return out;
}

void write_scale(std::ostream& md, const std::vector<RunRecord>& runs,
                 const ReproductionContext& context) {
  std::map<std::pair<std::string, std::string>, int> per_group;
  std::vector<double> rates, evaluations;
  for (const auto& r : runs) {
    ++per_group[{r.config.task, r.config.variant}];
    if (r.evals_per_s > 0) rates.push_back(r.evals_per_s);
    evaluations.push_back(r.evaluations);
  }
  int lo = 1 << 30, hi = 0;
  for (const auto& [k, n] : per_group) {
    lo = std::min(lo, n);
    hi = std::max(hi, n);
  }
  const auto& c = runs.front().config;
  const RunConfig paper_config;  // the paper's protocol: ruda's defaults
  const ScheduleCounts paper = schedule_counts(paper_config.variant_config().loop,
                                               paper_config.task_period, paper_config.iterations);
  // in the table and in the sentence below it
  const std::string targets =
      distinct(runs, [](const RunRecord& r) { return std::to_string(r.config.resolved_target()); });
  const std::string encoder_updates = distinct(
      runs, [](const RunRecord& r) { return std::to_string(schedule_of(r).encoder_updates); });
  md << "## Scale\n\n"
     << "| | these runs | the paper |\n|---|---|---|\n"
     << "| engine | " << distinct(runs, [](const RunRecord& r) { return r.config.engine; })
     << " | DART |\n"
     << "| tasks | " << distinct(runs, [](const RunRecord& r) { return r.config.task; })
     << " | navigation, forward, halfroll |\n"
     << "| variants | " << distinct(runs, [](const RunRecord& r) { return r.config.variant; })
     << " | ruda, aurora, rmes, mes, hc |\n"
     << "| seeds per group | "
     << (lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi))
     << " | 10 |\n"
     << "| iterations | "
     << distinct(runs, [](const RunRecord& r) { return std::to_string(r.config.iterations); })
     << " | 15000 |\n"
     << "| batch size | "
     << distinct(runs, [](const RunRecord& r) { return std::to_string(r.config.batch_size); })
     << " | 128 |\n"
     << "| archive target | " << targets << " | 5000 (navigation 1500) |\n"
     << "| alpha | "
     << distinct(runs, [](const RunRecord& r) { return format_number(r.config.alpha, 4); })
     << " | 5e-06 |\n"
     << "| encoder updates a run (RUDA, AURORA) | " << encoder_updates << " | "
     << paper.encoder_updates << " |\n"
     << "| task-solver calls a run (RUDA, R-MeS) | "
     << distinct(runs,
                 [](const RunRecord& r) { return std::to_string(schedule_of(r).solver_calls); })
     << " | " << paper.solver_calls << " |\n"
     << "| container refills a run | "
     << distinct(runs, [](const RunRecord& r) { return std::to_string(schedule_of(r).refills); })
     << " | " << paper.refills << " |\n"
     << "| evaluations per run (median) | " << format_number(median(evaluations), 6)
     << " | 1920256 |\n"
     << "| runs | " << runs.size() << " | 150 |\n\n";
  if (rates.empty()) return;
  // one paper-length run at the rate these runs reached; the machine runs `parallel_runs` at once
  const double rate = median(rates);
  const double per_run_s =
      (kPaperInitialBatches * kPaperBatch + kPaperIterations * kPaperBatch) / rate;
  const double protocol_s = per_run_s * kPaperRuns / std::max(1, context.parallel_runs);
  md << "At these runs' median rate of " << format_number(rate, 4) << " evaluations/s per run ("
     << context.parallel_runs << " run(s) at a time on " << std::thread::hardware_concurrency()
     << " cores), the paper's evaluations would take **" << format_number(per_run_s / 3600, 3)
     << " h** a run and its 150 runs **" << format_number(protocol_s / 86400, 3)
     << " days**. That is this grid's mix of work, not the paper's (a run here: " << encoder_updates
     << " encoder updates on archives of " << targets << " elites, " << c.batch_size
     << " offspring an iteration; the paper's: " << paper.encoder_updates
     << " updates on 5000, 128): `ruda bench --qd` projects the paper's "
        "run from each part's cost measured at its archive size and batch (docs/performance.md, "
        "\"Scaling\").\n\n";
}

void write_claims_table(std::ostream& md, const std::vector<ClaimResult>& results) {
  md << "## Claims\n\n"
     << "| claim | what the paper says | p (weakest pair) | p Holm | threshold | status | pairs "
        "as claimed | seeds needed |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    const Claim& c = r.claim;
    md << "| " << c.id << " | " << c.text << " | " << p_text(r.p) << " | " << p_text(r.p_adjusted)
       << " | " << format_number(c.threshold, 3) << (c.threshold_reported ? "" : " (not reported)")
       << " | **" << claim_status_name(r.status) << "**"
       << (r.status != ClaimStatus::kNotTested && !r.complete ? " (in part)" : "") << " | ";
    if (r.status == ClaimStatus::kNotTested) {
      md << "- | " << r.seeds_needed << " |\n";
    } else {
      md << r.agreeing << " of " << r.pairs.size() << " | " << r.seeds_needed << " |\n";
    }
  }
  md << "\nTwo-sided Wilcoxon rank-sum tests over the runs' final values (one per seed), "
        "Holm-Bonferroni within each claim, as the paper tests. A claim holds when every pair "
        "goes the claimed way with adjusted p below its threshold, is contradicted when a pair "
        "is significant the other way, and is otherwise not significant; *in part*: tested on "
        "the pairs whose groups were run, the others missing. *Seeds needed*: with "
        "that many seeds per variant the claim's pairs, all at the exact test's smallest p, "
        "could reach the threshold under Holm at all; with fewer, no data can make it "
        "hold.\n\n";
}

void write_claim_details(std::ostream& md, const std::vector<ClaimResult>& results) {
  md << "## Every pair\n\n";
  for (const auto& r : results) {
    const Claim& c = r.claim;
    md << "### " << c.id << ": " << c.text << "\n\n";
    if (!c.quote.empty()) md << "> " << c.quote << " (Section " << c.section << ")\n\n";
    if (!c.interpretation.empty()) md << "Measured as: " << c.interpretation << ".\n\n";
    auto say_missing = [&](const char* what) {
      md << what;
      for (std::size_t k = 0; k < r.missing.size(); ++k) md << (k ? ", " : "") << r.missing[k];
      md << ".\n\n";
    };
    if (r.status == ClaimStatus::kNotTested) {
      say_missing("Not tested: no runs for ");
      continue;
    }
    if (!r.complete) say_missing("Tested in part (Holm over the pairs below): no runs for ");
    md << "| task | metric | greater | lesser | median greater [IQR] | median lesser [IQR] | p "
          "| p Holm |\n|---|---|---|---|---|---|---|---|\n";
    auto find_group = [&](const std::string& task, const std::string& metric,
                          const std::string& v) -> const GroupValues& {
      for (const auto& g : r.groups) {
        if (g.task == task && g.metric == metric && g.variant == v) return g;
      }
      throw std::logic_error("claim group missing");
    };
    auto cell = [](const GroupValues& g) {
      return format_number(g.median, 4) + " [" + format_number(g.q25, 3) + ", " +
             format_number(g.q75, 3) + "]";
    };
    for (const auto& t : r.pairs) {
      md << "| " << t.task << " | " << t.metric << " | " << t.greater << " | " << t.lesser << " | "
         << cell(find_group(t.task, t.metric, t.greater)) << " | "
         << cell(find_group(t.task, t.metric, t.lesser)) << " | " << p_text(t.p) << " | "
         << p_text(t.p_adjusted) << (t.direction < 0 ? " (opposite)" : "") << " |\n";
    }
    md << "\nStatus: **" << claim_status_name(r.status) << "**; the smallest adjusted p these "
       << "runs allow is " << p_text(r.reachable_p) << ".";
    // a metric every run of the claim scores alike cannot separate anything at this scale
    std::set<std::pair<std::string, std::string>> said;
    for (const auto& g : r.groups) {
      const bool constant =
          std::all_of(r.groups.begin(), r.groups.end(), [&](const GroupValues& h) {
            return h.metric != g.metric || h.task != g.task ||
                   std::all_of(h.values.begin(), h.values.end(),
                               [&](double v) { return v == g.values.front(); });
          });
      if (constant && !g.values.empty() && said.insert({g.task, g.metric}).second) {
        md << " Every run has " << g.metric << " = " << format_number(g.values.front(), 4) << " on "
           << g.task << ": the metric does not separate the variants at this scale.";
      }
    }
    md << "\n\n";
  }
}

}  // namespace

ReproductionSummary write_reproduction(const std::vector<RunRecord>& runs,
                                       const std::vector<Claim>& claims, const std::string& out,
                                       const ReproductionContext& context) {
  if (runs.empty()) throw std::invalid_argument("no run folders to check the claims on");
  const std::vector<ClaimResult> results = check_claims(claims, runs);

  ReproductionSummary s;
  s.runs = static_cast<int>(runs.size());
  for (const auto& r : results) {
    switch (r.status) {
      case ClaimStatus::kHolds:
        ++s.holds;
        break;
      case ClaimStatus::kContradicted:
        ++s.contradicted;
        break;
      case ClaimStatus::kNotSignificant:
        ++s.not_significant;
        break;
      case ClaimStatus::kNotTested:
        ++s.not_tested;
        break;
    }
  }
  std::ostringstream md;
  md << "# The paper's claims, checked\n\n"
     << results.size() << " claims of the paper's Results section (tasks/analysis/"
     << "paper_claims.json) against " << runs.size() << " runs: " << s.holds << " hold, "
     << s.contradicted << " contradicted, " << s.not_significant << " not significant, "
     << s.not_tested << " not tested.\n\n";
  if (!context.command.empty()) md << "Made with:\n\n```\n" << context.command << "\n```\n\n";
  write_scale(md, runs, context);
  write_claims_table(md, results);
  if (!context.analysis_report.empty()) {
    md << "Figures and every variant's tables: [" << context.analysis_report << "]("
       << context.analysis_report << ").\n\n";
  }
  write_claim_details(md, results);

  fs::create_directories(out);
  s.claims = (fs::path(out) / "claims.json").string();
  s.report = (fs::path(out) / "reproduction.md").string();
  write_file_atomically(s.claims, claims_json(results).dump(2) + "\n");
  write_file_atomically(s.report, md.str());
  return s;
}

}  // namespace ruda
