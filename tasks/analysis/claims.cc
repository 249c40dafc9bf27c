#include "tasks/analysis/claims.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "engine/json_text.h"
#include "engine/util/quantiles.h"
#include "tasks/analysis/statistics.h"
#include "tasks/hexapod/qd_tasks.h"
#include "tasks/run/run_config.h"

namespace ruda {

extern const char* const kPaperClaimsJson;  // paper_claims.cc, generated from the JSON

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string field_string(const json& c, const char* key, const std::string& where,
                         bool required = true) {
  if (!c.contains(key)) {
    if (required) throw std::invalid_argument(where + ": '" + key + "' is missing");
    return "";
  }
  if (!c[key].is_string()) throw std::invalid_argument(where + ": '" + key + "' must be a string");
  return c[key].get<std::string>();
}

std::vector<std::string> names(const json& c, const char* key, const std::string& where,
                               void (*check)(const std::string&)) {
  if (!c.contains(key) || !c[key].is_array() || c[key].empty()) {
    throw std::invalid_argument(where + ": '" + key + "' must be a non-empty list of names");
  }
  std::vector<std::string> out;
  for (const auto& v : c[key]) {
    if (!v.is_string()) throw std::invalid_argument(where + ": '" + key + "' holds a non-string");
    try {
      check(v.get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": '" + key + "': " + e.what());
    }
    out.push_back(v.get<std::string>());
  }
  return out;
}

Claim parse_claim(const json& c, const std::string& where_in) {
  if (!c.is_object()) throw std::invalid_argument(where_in + ": a claim must be a JSON object");
  static const std::set<std::string> kKeys = {
      "id",      "section", "text",   "quote",     "interpretation",    "tasks",
      "metrics", "greater", "lesser", "threshold", "threshold_reported"};
  Claim claim;
  claim.id = field_string(c, "id", where_in);
  const std::string where = where_in + ": claim " + claim.id;
  for (const auto& [key, value] : c.items()) {
    if (!kKeys.count(key)) throw std::invalid_argument(where + ": unknown key '" + key + "'");
  }
  claim.section = field_string(c, "section", where, false);
  claim.text = field_string(c, "text", where);
  claim.quote = field_string(c, "quote", where, false);
  claim.interpretation = field_string(c, "interpretation", where, false);
  claim.tasks = names(c, "tasks", where, [](const std::string& s) { parse_task(s); });
  claim.greater = names(c, "greater", where, [](const std::string& s) { parse_variant(s); });
  claim.lesser = names(c, "lesser", where, [](const std::string& s) { parse_variant(s); });
  for (const auto& g : claim.greater) {
    if (std::find(claim.lesser.begin(), claim.lesser.end(), g) != claim.lesser.end()) {
      throw std::invalid_argument(where + ": variant '" + g + "' is both greater and lesser");
    }
  }
  if (!c.contains("metrics") || !c["metrics"].is_array() || c["metrics"].empty()) {
    throw std::invalid_argument(where + ": 'metrics' must be a non-empty list");
  }
  for (const auto& m : c["metrics"]) claim.metrics.push_back(parse_metric(m, where));
  if (!c.contains("threshold") || !c["threshold"].is_number()) {
    throw std::invalid_argument(where + ": 'threshold' must be a number");
  }
  claim.threshold = c["threshold"].get<double>();
  if (!(claim.threshold > 0 && claim.threshold <= 1)) {
    throw std::invalid_argument(where + ": 'threshold' must be in (0, 1]");
  }
  if (c.contains("threshold_reported")) {
    if (!c["threshold_reported"].is_boolean()) {
      throw std::invalid_argument(where + ": 'threshold_reported' must be true or false");
    }
    claim.threshold_reported = c["threshold_reported"].get<bool>();
  }
  return claim;
}

// values of one (task, variant, metric) over its runs, by seed (runs are sorted so)
GroupValues group_values(const std::vector<const RunRecord*>& runs, const std::string& task,
                         const std::string& variant, const MetricSpec& m) {
  GroupValues g{task, variant, metric_id(m), {}, kNaN, kNaN, kNaN};
  for (const RunRecord* r : runs) {
    const double v = run_metric(*r, m);
    if (!std::isnan(v)) g.values.push_back(v);
  }
  if (!g.values.empty()) {
    g.median = median(g.values);
    const auto iqr = interquartile_range(g.values);
    g.q25 = iqr[0];
    g.q75 = iqr[1];
  }
  return g;
}

}  // namespace

const char* claim_status_name(ClaimStatus s) {
  switch (s) {
    case ClaimStatus::kHolds:
      return "holds";
    case ClaimStatus::kContradicted:
      return "contradicted";
    case ClaimStatus::kNotSignificant:
      return "not significant";
    case ClaimStatus::kNotTested:
      return "not tested";
  }
  return "unknown";
}

std::vector<Claim> parse_claims(const std::string& text, const std::string& source) {
  const json j = parse_json_unique_keys(text, source);
  if (!j.is_object() || !j.contains("claims") || !j["claims"].is_array()) {
    throw std::invalid_argument(source + ": expected an object with a 'claims' list");
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "claims" && key != "paper" && key != "notes") {
      throw std::invalid_argument(source + ": unknown key '" + key + "'");
    }
  }
  std::vector<Claim> claims;
  std::set<std::string> ids;
  for (const auto& c : j["claims"]) {
    claims.push_back(parse_claim(c, source));
    if (!ids.insert(claims.back().id).second) {
      throw std::invalid_argument(source + ": claim id '" + claims.back().id + "' is repeated");
    }
  }
  return claims;
}

const std::vector<Claim>& paper_claims() {
  static const std::vector<Claim> claims = parse_claims(kPaperClaimsJson, "paper_claims.json");
  return claims;
}

double smallest_rank_sum_p(std::size_t n_a, std::size_t n_b) {
  // C(n_a + n_b, n_a) in floating point: exact enough for a bound, and no overflow
  double c = 1;
  for (std::size_t k = 1; k <= n_a; ++k)
    c = c * static_cast<double>(n_b + k) / static_cast<double>(k);
  return std::min(1.0, 2.0 / c);
}

int seeds_needed(std::size_t pairs, double threshold) {
  for (int n = 1; n <= 1000; ++n) {
    if (static_cast<double>(pairs) * smallest_rank_sum_p(n, n) < threshold) return n;
  }
  return 0;
}

namespace {

using RunsByGroup = std::map<std::pair<std::string, std::string>, std::vector<const RunRecord*>>;
using ClaimValues = std::map<std::tuple<std::string, std::string, std::string>, GroupValues>;

// every group the claim needs, once per (task, metric), into res.groups; those not run into
// res.missing
ClaimValues claim_values(const Claim& claim, const RunsByGroup& by_group, ClaimResult& res) {
  ClaimValues values;
  for (const auto& task : claim.tasks) {
    for (const auto& m : claim.metrics) {
      for (const auto* side : {&claim.greater, &claim.lesser}) {
        for (const auto& v : *side) {
          auto it = by_group.find({task, v});
          if (it == by_group.end()) {
            const std::string name = task + "/" + v;
            if (std::find(res.missing.begin(), res.missing.end(), name) == res.missing.end()) {
              res.missing.push_back(name);
            }
            continue;
          }
          GroupValues g = group_values(it->second, task, v, m);
          values[{task, g.metric, v}] = g;
          res.groups.push_back(std::move(g));
        }
      }
    }
  }
  return values;
}

// one rank-sum test per (task, metric, greater, lesser) pair the values allow, into res.pairs;
// returns their p-values in order, and the smallest p any pair's sizes can reach in *smallest
std::vector<double> test_pairs(const Claim& claim, const ClaimValues& values, ClaimResult& res,
                               double* smallest) {
  std::vector<double> p;
  *smallest = 1;
  for (const auto& task : claim.tasks) {
    for (const auto& m : claim.metrics) {
      const std::string id = metric_id(m);
      for (const auto& a : claim.greater) {
        for (const auto& b : claim.lesser) {
          // a pair with a group not run is left out (the claim is then tested in part)
          const auto ia = values.find({task, id, a}), ib = values.find({task, id, b});
          if (ia == values.end() || ib == values.end()) continue;
          const GroupValues &ga = ia->second, &gb = ib->second;
          PairTest t{task, id, a, b, ga.values.size(), gb.values.size(), ga.median, gb.median};
          if (ga.values.empty() || gb.values.empty()) {
            res.missing.push_back(task + "/" + (ga.values.empty() ? a : b) + " (" + id + ")");
            continue;
          }
          const RankSumResult r = wilcoxon_rank_sum(ga.values, gb.values);
          t.u = r.u;
          t.p = r.p;
          t.exact = r.exact;
          const double half = 0.5 * static_cast<double>(t.n_greater * t.n_lesser);
          t.direction = r.u > half ? 1 : r.u < half ? -1 : 0;
          *smallest = std::min(*smallest, smallest_rank_sum_p(t.n_greater, t.n_lesser));
          p.push_back(r.p);
          res.pairs.push_back(t);
        }
      }
    }
  }
  return p;
}

// the claim's status from its pairs' Holm-adjusted p-values and directions
void decide(const Claim& claim, const std::vector<double>& p, double smallest, ClaimResult& res) {
  const std::vector<double> adjusted = holm_bonferroni(p);
  bool all_hold = true, contradicted = false;
  res.p = res.p_adjusted = 0;
  for (std::size_t k = 0; k < res.pairs.size(); ++k) {
    PairTest& t = res.pairs[k];
    t.p_adjusted = adjusted[k];
    res.p = std::max(res.p, t.p);
    res.p_adjusted = std::max(res.p_adjusted, t.p_adjusted);
    const bool significant = t.p_adjusted < claim.threshold;
    if (t.direction > 0) ++res.agreeing;
    if (!(significant && t.direction > 0)) all_hold = false;
    if (significant && t.direction < 0) contradicted = true;
  }
  res.reachable_p = std::min(1.0, static_cast<double>(res.pairs.size()) * smallest);
  res.status = contradicted ? ClaimStatus::kContradicted
               : all_hold   ? ClaimStatus::kHolds
                            : ClaimStatus::kNotSignificant;
}

}  // namespace

std::vector<ClaimResult> check_claims(const std::vector<Claim>& claims,
                                      const std::vector<RunRecord>& runs) {
  RunsByGroup by_group;
  for (const auto& r : runs) by_group[{r.config.task, r.config.variant}].push_back(&r);
  for (auto& [key, g] : by_group) {
    std::sort(g.begin(), g.end(), [](auto* a, auto* b) { return a->config.seed < b->config.seed; });
  }
  std::vector<ClaimResult> results;
  for (const Claim& claim : claims) {
    ClaimResult res;
    res.claim = claim;
    const std::size_t pairs =
        claim.tasks.size() * claim.metrics.size() * claim.greater.size() * claim.lesser.size();
    res.seeds_needed = seeds_needed(pairs, claim.threshold);
    const ClaimValues values = claim_values(claim, by_group, res);
    double smallest = 1;
    const std::vector<double> p = test_pairs(claim, values, res, &smallest);
    res.complete = res.missing.empty();
    if (res.pairs.empty()) {
      res.p = res.p_adjusted = res.reachable_p = kNaN;
    } else {
      decide(claim, p, smallest, res);
    }
    results.push_back(std::move(res));
  }
  return results;
}

namespace {

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(); }

}  // namespace

void to_json(json& j, const GroupValues& g) {
  j = {{"task", g.task},
       {"variant", g.variant},
       {"metric", g.metric},
       {"runs", g.values.size()},
       {"median", number_or_null(g.median)},
       {"q25", number_or_null(g.q25)},
       {"q75", number_or_null(g.q75)},
       {"values", g.values}};
}

void to_json(json& j, const PairTest& t) {
  j = {{"task", t.task},
       {"metric", t.metric},
       {"greater", t.greater},
       {"lesser", t.lesser},
       {"n_greater", t.n_greater},
       {"n_lesser", t.n_lesser},
       {"median_greater", number_or_null(t.median_greater)},
       {"median_lesser", number_or_null(t.median_lesser)},
       {"u", t.u},
       {"p", t.p},
       {"p_adjusted", t.p_adjusted},
       {"method", t.exact ? "exact" : "normal"},
       {"direction", t.direction > 0   ? "as claimed"
                     : t.direction < 0 ? "opposite"
                                       : "even"}};
}

void to_json(json& j, const ClaimResult& r) {
  const Claim& c = r.claim;
  json metrics = json::array();
  for (const auto& m : c.metrics) metrics.push_back(metric_json(m));
  j = {{"id", c.id},
       {"section", c.section},
       {"text", c.text},
       {"tasks", c.tasks},
       {"metrics", metrics},
       {"greater", c.greater},
       {"lesser", c.lesser},
       {"threshold", c.threshold},
       {"threshold_reported", c.threshold_reported},
       {"status", claim_status_name(r.status)},
       {"p", number_or_null(r.p)},
       {"p_adjusted", number_or_null(r.p_adjusted)},
       {"pairs_as_claimed", r.agreeing},
       {"pairs", r.pairs},
       {"reachable_p", number_or_null(r.reachable_p)},
       {"seeds_needed", r.seeds_needed},
       {"complete", r.complete},
       {"missing", r.missing},
       {"groups", r.groups}};
}

json claims_json(const std::vector<ClaimResult>& results) {
  json list = json::array();
  for (const ClaimResult& r : results) list.push_back(r);
  return list;
}

}  // namespace ruda
