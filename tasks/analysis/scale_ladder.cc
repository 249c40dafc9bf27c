#include "tasks/analysis/scale_ladder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/json_text.h"
#include "engine/util/atomic_file.h"
#include "engine/util/file_read.h"
#include "engine/util/number_format.h"
#include "engine/util/quantiles.h"
#include "tasks/analysis/analysis.h"
#include "tasks/analysis/gnuplot.h"
#include "tasks/analysis/statistics.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json read_json_file(const fs::path& path, const char* what) {
  return parse_json_unique_keys(read_file(path.string(), what, kMaxTextFileBytes), path.string());
}

// a field of a claims.json pair: a number (null, as claims.json writes a missing median, is NaN)
double number_at(const json& o, const char* key, const std::string& where) {
  if (!o.contains(key)) throw std::runtime_error(where + ": no '" + key + "'");
  if (o[key].is_null()) return std::nan("");
  if (!o[key].is_number()) throw std::runtime_error(where + ": '" + key + "' must be a number");
  return o[key].get<double>();
}

std::string text_at(const json& o, const char* key, const std::string& where) {
  if (!o.contains(key) || !o[key].is_string())
    throw std::runtime_error(where + ": '" + key + "' must be a string");
  return o[key].get<std::string>();
}

// a name the ladder writes into file names, CSV cells and tables: letters, digits, '_', '.', '-'
std::string name_at(const json& o, const char* key, const std::string& where) {
  const std::string s = text_at(o, key, where);
  const bool plain = !s.empty() && s != "." && s != ".." &&
                     s.find_first_not_of(
                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                         "0123456789_.-") == std::string::npos;
  if (!plain) {
    throw std::runtime_error(where + ": '" + key +
                             "' must be a plain name (letters, digits, '_', '.', '-')");
  }
  return s;
}

std::string status_at(const json& o, const std::string& where) {
  const std::string s = text_at(o, "status", where);
  for (const char* known : {"holds", "contradicted", "not significant", "not tested"})
    if (s == known) return s;
  throw std::runtime_error(where + ": unknown status '" + s + "'");
}

// the grid's finished runs: their iterations, seeds and median evaluations
LadderRung read_rung(const fs::path& grid) {
  LadderRung rung;
  rung.folder = grid.string();
  const fs::path runs = grid / "runs";
  if (!fs::is_directory(runs))
    throw std::runtime_error(rung.folder + " is not a grid of ruda reproduce (no runs/)");
  std::set<int> iterations, seeds;
  std::vector<double> evaluations;
  for (const auto& entry : fs::directory_iterator(runs)) {
    if (!entry.is_directory()) continue;
    const RunFolder run(entry.path());
    run.require_run();
    run.require_finished();
    RunConfig config;
    read_run_config_file(run.config().string(), config);
    const json summary = read_json_file(run.summary(), "summary file");
    const std::string where = run.summary().string();
    iterations.insert(static_cast<int>(number_at(summary, "iterations", where)));
    seeds.insert(static_cast<int>(config.seed));
    evaluations.push_back(number_at(summary, "evaluations", where));
  }
  if (evaluations.empty()) throw std::runtime_error(rung.folder + " holds no runs");
  rung.iterations.assign(iterations.begin(), iterations.end());
  rung.seeds.assign(seeds.begin(), seeds.end());
  rung.evaluations = median(evaluations);
  rung.runs = evaluations.size();
  return rung;
}

// the points of one claim on one grid, from its claims.json entry
void read_claim_points(const json& claim, const std::string& where, std::size_t rung,
                       std::vector<LadderPoint>& out) {
  const std::string id = name_at(claim, "id", where), status = status_at(claim, where);
  if (!claim.contains("pairs") || !claim["pairs"].is_array())
    throw std::runtime_error(where + ": claim " + id + " has no 'pairs' list");
  const std::string at = where + ": claim " + id;
  const double threshold = number_at(claim, "threshold", at);
  const double seeds = number_at(claim, "seeds_needed", at);
  if (!(threshold > 0 && threshold < 1))
    throw std::runtime_error(at + ": 'threshold' must be in (0, 1)");
  if (!(seeds >= 0 && seeds <= 1e6)) throw std::runtime_error(at + ": 'seeds_needed' out of range");
  for (const json& pair : claim["pairs"]) {
    LadderPoint p;
    p.claim = id;
    p.status = status;
    p.rung = rung;
    p.threshold = threshold;
    p.claim_pairs = claim["pairs"].size();
    p.seeds_needed = static_cast<int>(seeds);
    p.task = name_at(pair, "task", at);
    p.metric = name_at(pair, "metric", at);
    p.greater = name_at(pair, "greater", at);
    p.lesser = name_at(pair, "lesser", at);
    const double ng = number_at(pair, "n_greater", at), nl = number_at(pair, "n_lesser", at);
    if (!(ng >= 1 && nl >= 1)) throw std::runtime_error(at + ": a pair with an empty group");
    p.n_greater = static_cast<std::size_t>(ng);
    p.n_lesser = static_cast<std::size_t>(nl);
    p.median_greater = number_at(pair, "median_greater", at);
    p.median_lesser = number_at(pair, "median_lesser", at);
    p.effect = number_at(pair, "u", at) / (ng * nl);
    if (!(p.effect >= 0 && p.effect <= 1))
      throw std::runtime_error(at + ": 'u' must lie in [0, n_greater n_lesser]");
    p.p = number_at(pair, "p", at);
    p.p_adjusted = number_at(pair, "p_adjusted", at);
    out.push_back(p);
  }
}

std::string pair_name(const LadderPoint& p) {
  return p.task + " " + p.metric + ": " + p.greater + " > " + p.lesser;
}

std::string ints(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(v[i]);
  }
  return s;
}

// the points of one claim, grouped by pair in first-seen order
std::vector<std::vector<const LadderPoint*>> pairs_of(const ScaleLadder& l, const std::string& c) {
  std::vector<std::string> names;
  std::map<std::string, std::vector<const LadderPoint*>> by_name;
  for (const auto& p : l.points) {
    if (p.claim != c) continue;
    const std::string n = pair_name(p);
    if (!by_name.count(n)) names.push_back(n);
    by_name[n].push_back(&p);
  }
  std::vector<std::vector<const LadderPoint*>> out;
  for (const auto& n : names) out.push_back(by_name[n]);
  return out;
}

std::string ladder_csv(const ScaleLadder& l) {
  std::string csv =
      "claim,status,task,metric,greater,lesser,iterations,evaluations,n_greater,n_lesser,"
      "median_greater,median_lesser,effect_a,p,p_adjusted,seeds_for_power\n";
  for (const auto& p : l.points) {
    const LadderRung& r = l.rungs[p.rung];
    csv += p.claim + "," + p.status + "," + p.task + "," + p.metric + "," + p.greater + "," +
           p.lesser + "," + ints(r.iterations) + "," + format_number(r.evaluations, 10) + "," +
           std::to_string(p.n_greater) + "," + std::to_string(p.n_lesser) + "," +
           format_number(p.median_greater, 10) + "," + format_number(p.median_lesser, 10) + "," +
           format_number(p.effect, 10) + "," + format_number(p.p, 10) + "," +
           format_number(p.p_adjusted, 10) + "," + std::to_string(p.seeds_for_power()) + "\n";
  }
  return csv;
}

// how a pair's effect moves from the smallest grid to the largest: rising (toward the claimed
// direction), falling or flat (within 0.05), and where it ends: the claimed way, against the
// claim, or near even (within 0.05 of 0.5)
std::string trend(const std::vector<const LadderPoint*>& pts) {
  if (pts.size() < 2) return "one scale";
  const double first = pts.front()->effect, last = pts.back()->effect;
  const std::string end = std::abs(last - 0.5) < 0.05 ? "ends near even"
                          : last > 0.5                ? "ends as claimed"
                                                      : "ends against the claim";
  if (std::abs(last - first) < 0.05) return "flat, " + end;
  return (last > first ? "rising, " : "falling, ") + end;
}

void write_claim_table(const ScaleLadder& l, const std::string& claim, std::ostream& md) {
  md << "## " << claim << "\n\n| pair |";
  for (const auto& r : l.rungs) md << " " << format_number(r.evaluations, 6) << " evals |";
  md << " trend | seeds for 80 % power |\n|---|";
  for (std::size_t i = 0; i <= l.rungs.size() + 1; ++i) md << "---|";
  md << "\n";
  for (const auto& pts : pairs_of(l, claim)) {
    md << "| " << pair_name(*pts.front()) << " |";
    std::size_t k = 0;
    for (std::size_t r = 0; r < l.rungs.size(); ++r) {
      if (k < pts.size() && pts[k]->rung == r) {
        const LadderPoint& p = *pts[k++];
        md << " " << format_number(p.median_greater, 3) << " vs "
           << format_number(p.median_lesser, 3) << ", A " << format_number(p.effect, 2) << ", p "
           << format_number(p.p, 2) << " (Holm " << format_number(p.p_adjusted, 2) << ") |";
      } else {
        md << " - |";
      }
    }
    const int seeds = pts.back()->seeds_for_power();
    md << " " << trend(pts) << " | " << (seeds > 0 ? std::to_string(seeds) : "-") << " |\n";
  }
  md << "| claim's status |";
  for (const auto& s : l.statuses.at(claim)) md << " " << s << " |";
  md << " | |\n\n![" << claim << "](ladder-" << claim << ".png)\n\n";
}

// the claim's figure: A against evaluations a run (log scale), a line per pair
void append_claim_figure(const ScaleLadder& l, const std::string& claim, const fs::path& out,
                         std::string& script, std::vector<std::string>& outputs) {
  const auto pairs = pairs_of(l, claim);
  const std::string data = (out / "data" / ("ladder-" + claim + ".csv")).string();
  std::string csv = "evaluations";
  for (const auto& pts : pairs) {
    csv += ',';
    csv += pair_name(*pts.front());
  }
  csv += "\n";
  for (std::size_t r = 0; r < l.rungs.size(); ++r) {
    csv += format_number(l.rungs[r].evaluations, 10);
    for (const auto& pts : pairs) {
      auto at =
          std::find_if(pts.begin(), pts.end(), [&](const LadderPoint* p) { return p->rung == r; });
      csv += ',';
      csv += at == pts.end() ? std::string("NaN") : format_number((*at)->effect, 10);
    }
    csv += "\n";
  }
  write_file_atomically(data, csv);
  const std::string png = (out / ("ladder-" + claim + ".png")).string();
  script += "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
            gnuplot_quoted(claim +
                           ": effect against scale (A = chance a run of the greater "
                           "variant beats one of the lesser)") +
            "\nplot 0.5 with lines dt 2 lc rgb 'gray' title 'no effect'";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    script += ", " + gnuplot_quoted(data) + " every ::1 using 1:" + std::to_string(k + 2) +
              " with linespoints lw 2 pt 7 title " + gnuplot_quoted(pair_name(*pairs[k].front()));
  }
  script += "\n";
  outputs.push_back(png);
}

}  // namespace

int LadderPoint::seeds_for_power() const {
  const int n = rank_sum_seeds_for_power(effect, threshold / static_cast<double>(claim_pairs), 0.8);
  return n > 0 ? std::max(n, seeds_needed) : 0;
}

ScaleLadder read_scale_ladder(const std::vector<std::string>& grids,
                              const std::vector<std::string>& claims) {
  if (grids.size() < 2) throw std::invalid_argument("a ladder needs two grids or more");
  refuse_repeated_folders(grids, "grid", "grid");
  ScaleLadder l;
  for (const auto& g : grids) l.rungs.push_back(read_rung(g));
  std::sort(l.rungs.begin(), l.rungs.end(),
            [](const LadderRung& a, const LadderRung& b) { return a.evaluations < b.evaluations; });
  l.claims = claims;
  for (std::size_t r = 0; r < l.rungs.size(); ++r) {
    const fs::path file = fs::path(l.rungs[r].folder) / "claims.json";
    const std::string where = file.string();
    const json list = read_json_file(file, "claims file");
    if (!list.is_array()) throw std::runtime_error(where + ": expected a list of claims");
    std::vector<std::string> ids;  // every claim's, checked: they name files
    for (const json& c : list) {
      ids.push_back(name_at(c, "id", where));
      if (std::count(ids.begin(), ids.end(), ids.back()) > 1)
        throw std::runtime_error(where + ": claim " + ids.back() + " is listed twice");
    }
    if (l.claims.empty()) l.claims = ids;
    for (const auto& id : l.claims) {
      auto c = std::find_if(list.begin(), list.end(), [&](const json& c) {
        return c.is_object() && c.contains("id") && c["id"] == id;
      });
      if (c == list.end()) throw std::runtime_error(where + " has no claim " + id);
      l.statuses[id].push_back(status_at(*c, where));
      read_claim_points(*c, where, r, l.points);
    }
  }
  // claim by claim, each claim's rung by rung
  std::stable_sort(l.points.begin(), l.points.end(),
                   [&](const LadderPoint& a, const LadderPoint& b) {
                     const auto ca = std::find(l.claims.begin(), l.claims.end(), a.claim);
                     const auto cb = std::find(l.claims.begin(), l.claims.end(), b.claim);
                     return ca < cb;
                   });
  return l;
}

std::vector<std::string> write_scale_ladder(const ScaleLadder& l, const std::string& out_dir) {
  const fs::path out(out_dir);
  fs::create_directories(out / "data");
  std::ostringstream md;
  md << "# How the claims move with scale\n\nEach column is a grid of `ruda reproduce`; each cell "
        "the medians of the greater and the lesser variant, the effect A (the chance that a run "
        "of the greater beats one of the lesser: 0.5 none, above it the claimed way), the pair's "
        "two-sided rank-sum p and its Holm-adjusted p within the claim.\n\n"
     << "| grid | iterations | seeds | runs | evaluations a run (median) "
        "|\n|---|---|---|---|---|\n";
  for (const auto& r : l.rungs) {
    md << "| " << r.folder << " | " << ints(r.iterations) << " | " << ints(r.seeds) << " | "
       << r.runs << " | " << format_number(r.evaluations, 6) << " |\n";
  }
  // the fewest runs a side behind any A of the tables, for the caution below
  std::size_t fewest = 0;
  for (const auto& p : l.points) {
    const std::size_t n = std::min(p.n_greater, p.n_lesser);
    fewest = fewest == 0 ? n : std::min(fewest, n);
  }
  md << "\nTrend: how A moves from the smallest grid to the largest (rising: toward the claimed "
        "direction; flat: within 0.05), and where it ends (as claimed, against the claim, or "
        "near even: within 0.05 of 0.5). Seeds for 80 % power: "
        "how many runs a variant would make the pair significant at the claim's threshold over "
        "its pairs (Bonferroni, Holm's strictest step) four times in five, were the effect the "
        "largest grid's A (Noether's approximation, which asks too many when A is near 1; never "
        "fewer than the claim's seeds needed; - when A is not above 0.5). A from "
     << fewest << " runs a side is itself uncertain: read it as an order of magnitude.\n\n";
  // the decades around the grids, so the dashed 0.5 spans the whole axis (a function is drawn
  // over the data's range when the range is autoscaled)
  const double lo = std::pow(10.0, std::floor(std::log10(l.rungs.front().evaluations)));
  const double hi = std::pow(10.0, std::ceil(std::log10(l.rungs.back().evaluations) + 1e-9));
  std::string script =
      "set terminal pngcairo size 1000,600 font ',10' noenhanced\nset datafile separator ','\n"
      "set logscale x\nset xrange [" +
      format_number(lo, 10) + ":" + format_number(hi, 10) +
      "]\nset xlabel 'evaluations a run (log scale)'\nset ylabel 'effect A'\n"
      "set yrange [0:1]\nset grid\nset key outside below\n";
  std::vector<std::string> figures;
  for (const auto& c : l.claims) {
    write_claim_table(l, c, md);
    append_claim_figure(l, c, out, script, figures);
  }
  const std::string csv = (out / "ladder.csv").string(), page = (out / "ladder.md").string();
  write_file_atomically(csv, ladder_csv(l));
  run_gnuplot(script, (out / ".ladder.gp").string(), figures);
  write_file_atomically(page, md.str());
  std::vector<std::string> written = {page, csv};
  written.insert(written.end(), figures.begin(), figures.end());
  return written;
}

}  // namespace ruda
