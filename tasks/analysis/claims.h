// The paper's claims as data (paper_claims.json, compiled in) and their check against runs.
//
// A claim says that on each of its tasks and metrics every `greater` variant beats every
// `lesser` one; each such pair is a two-sided Wilcoxon rank-sum test over the runs' values (one
// per seed), as the paper tests, Holm-Bonferroni adjusted within the claim. Its status:
//   holds           every pair in the claimed direction with adjusted p < threshold
//   contradicted    some pair significant (adjusted p < threshold) the other way
//   not significant otherwise
//   not tested      no pair can be tested: a group of each has no runs
// A pair whose group has no runs (a task or variant left out of the grid) is left out; the
// claim is then tested on the others, Holm over those, and marked incomplete with what is
// missing. The claim's p and p_adjusted are its weakest pair's (the largest), since it holds only
// if all pairs do.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tasks/analysis/run_metrics.h"
#include "tasks/run/run_records.h"

namespace ruda {

struct Claim {
  std::string id, section, text, quote, interpretation;
  std::vector<std::string> tasks;
  std::vector<MetricSpec> metrics;
  std::vector<std::string> greater, lesser;  // variants
  double threshold = 0.05;
  bool threshold_reported = true;  // false: the paper gives no p-value; 0.05 is used
};

// the claims compiled in from tasks/analysis/paper_claims.json
const std::vector<Claim>& paper_claims();

// claims from JSON text ({"claims": [...]}); throws std::invalid_argument naming the source, the
// claim and the key for anything malformed, unknown or out of range
std::vector<Claim> parse_claims(const std::string& text, const std::string& source);

struct GroupValues {
  std::string task, variant, metric;  // metric_id
  std::vector<double> values;         // one per run, by seed; NaN dropped
  double median = 0, q25 = 0, q75 = 0;
};

struct PairTest {
  std::string task, metric, greater, lesser;  // the claim says greater > lesser
  std::size_t n_greater = 0, n_lesser = 0;
  double median_greater = 0, median_lesser = 0;
  double u = 0;  // Mann-Whitney U of `greater`
  double p = 1, p_adjusted = 1;
  bool exact = false;
  int direction = 0;  // +1 greater tends larger (U > n n' / 2), -1 smaller, 0 even
};

enum class ClaimStatus { kHolds, kContradicted, kNotSignificant, kNotTested };
const char* claim_status_name(ClaimStatus s);  // "holds", "contradicted", ...

struct ClaimResult {
  Claim claim;
  ClaimStatus status = ClaimStatus::kNotTested;
  double p = 1, p_adjusted = 1;  // the weakest pair's; NaN when not tested
  std::vector<PairTest> pairs;
  std::vector<GroupValues> groups;
  std::vector<std::string> missing;  // "task/variant" with no runs
  bool complete = false;             // every pair of the claim tested
  int agreeing = 0;                  // pairs in the claimed direction, significant or not
  // the smallest adjusted p these runs could give at all (every pair at the exact test's
  // minimum), and the seeds per variant needed before the threshold can be reached
  double reachable_p = 1;
  int seeds_needed = 0;
};

// checks every claim against runs (finished run folders read back)
std::vector<ClaimResult> check_claims(const std::vector<Claim>& claims,
                                      const std::vector<RunRecord>& runs);

// the smallest two-sided exact rank-sum p for samples of n_a and n_b: 2 / C(n_a + n_b, n_a)
double smallest_rank_sum_p(std::size_t n_a, std::size_t n_b);

// the seeds per variant (equal groups) with which `pairs` comparisons under Holm can all reach
// p < threshold: the smallest n with pairs * 2 / C(2n, n) < threshold
int seeds_needed(std::size_t pairs, double threshold);

// claims.json's objects: a claim's result, its pairs and groups
void to_json(nlohmann::json& j, const GroupValues& g);
void to_json(nlohmann::json& j, const PairTest& t);
void to_json(nlohmann::json& j, const ClaimResult& r);
// claims.json: a list with one object per claim
nlohmann::json claims_json(const std::vector<ClaimResult>& results);

}  // namespace ruda
