#include "tasks/hexapod/hand_coded_grids.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {

const char* space_name(HandCodedSpace space) {
  return space == HandCodedSpace::kDutyFactor ? "duty_factor" : "body_orientation";
}

std::array<double, 6> space_coordinates(HandCodedSpace space, const Individual& e) {
  const int first =
      space == HandCodedSpace::kDutyFactor ? kFeatureDutyFactor : kFeatureBodyOrientation;
  std::array<double, 6> c;
  for (int k = 0; k < 6; ++k) c[k] = e.features.at(first + k);
  return c;
}

long grid_cell(const std::array<double, 6>& c) {
  long cell = 0;
  for (double v : c) {
    const long level = std::clamp<long>(std::lround(v * (kGridLevels - 1)), 0, kGridLevels - 1);
    cell = cell * kGridLevels + level;
  }
  return cell;
}

std::array<int, 2> nested_position(long cell) {
  int level[6];
  for (int k = 5; k >= 0; --k) {
    level[k] = static_cast<int>(cell % kGridLevels);
    cell /= kGridLevels;
  }
  return {level[0] * 25 + level[2] * 5 + level[4], level[1] * 25 + level[3] * 5 + level[5]};
}

std::vector<double> best_score_per_cell(HandCodedSpace space, const std::vector<Individual>& elites,
                                        const std::vector<double>& scores) {
  if (scores.size() != elites.size()) throw std::invalid_argument("one score per elite");
  std::vector<double> best(kGridCells, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < elites.size(); ++i) {
    double& b = best[grid_cell(space_coordinates(space, elites[i]))];
    if (std::isnan(b) || scores[i] > b) b = scores[i];
  }
  return best;
}

std::vector<double> coverage_curve(const std::vector<double>& best,
                                   const std::vector<double>& thresholds) {
  std::vector<double> out;
  for (double f : thresholds) {
    long n = 0;
    for (double b : best) n += !std::isnan(b) && b >= f;
    out.push_back(static_cast<double>(n) / static_cast<double>(best.size()));
  }
  return out;
}

}  // namespace ruda
