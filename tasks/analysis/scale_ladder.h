// How each claim moves with scale: the same claims checked on grids of increasing size (each a
// `ruda reproduce` folder, the same seeds and variants at more evaluations a run), put side by
// side. Per pair of a claim (task, metric, the variant the paper says is greater, the lesser) and
// grid: the groups' medians, the effect's size as Vargha and Delaney's A (U / (n n'): the chance
// that a run of the greater variant beats one of the lesser, 0.5 for no effect, above it the
// claimed way), the pair's p and Holm p, the claim's status, and the seeds a variant that would
// decide the pair at the largest grid's effect. So a reader can tell whether a "not
// significant" at small scale is heading toward the paper's result or away from it.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace ruda {

// one grid of the ladder
struct LadderRung {
  std::string folder;
  std::vector<int> iterations;  // the runs' iteration counts (one value for a uniform grid)
  std::vector<int> seeds;       // the runs' seeds
  double evaluations = 0;       // median evaluations a run
  std::size_t runs = 0;
};

// one pair of a claim on one grid
struct LadderPoint {
  std::string claim, status;  // the claim's status on this grid
  std::string task, metric, greater, lesser;
  std::size_t rung = 0;  // index into ScaleLadder::rungs
  std::size_t n_greater = 0, n_lesser = 0;
  double median_greater = 0, median_lesser = 0;
  double effect = 0.5;  // A = U / (n_greater n_lesser)
  double p = 1, p_adjusted = 1;
  // the claim's: its threshold, pairs on this grid and the seeds with which it can hold at all
  double threshold = 0.05;
  std::size_t claim_pairs = 1;
  int seeds_needed = 0;
  // seeds a variant for 80 % power at this A and the claim's threshold over its pairs
  // (Bonferroni, Holm's strictest step; rank_sum_seeds_for_power), at least seeds_needed;
  // 0 when A <= 0.5
  int seeds_for_power() const;
};

struct ScaleLadder {
  std::vector<LadderRung> rungs;  // by evaluations a run, smallest first
  std::vector<std::string> claims;
  std::map<std::string, std::vector<std::string>> statuses;  // claim: its status on each rung
  std::vector<LadderPoint> points;                           // claim by claim, then rung by rung
};

// reads each grid's claims.json and its runs' summary.json and config.json, keeping `claims`
// (every claim of the first grid when empty); throws (std::runtime_error, std::invalid_argument)
// naming the file or the claim for a grid that is missing, malformed, has not finished, or
// lacks a claim
ScaleLadder read_scale_ladder(const std::vector<std::string>& grids,
                              const std::vector<std::string>& claims);

// ladder.csv (a row per point), ladder.md (a table per claim) and a figure per claim
// (ladder-CLAIM.png: the effect against evaluations a run, log scale) into out, which exists;
// returns the files written
std::vector<std::string> write_scale_ladder(const ScaleLadder& ladder, const std::string& out);

}  // namespace ruda
