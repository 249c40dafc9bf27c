// The hand-coded spaces the paper measures diversity in, unrelated to the tasks (Cully et al.
// 2015): the Duty-Factor space (the six legs' duty factors) and the Body-Orientation space (the
// fractions of time roll, pitch and yaw are above / below +-0.005 pi), each a 6-D grid with five
// levels per dimension (0, 0.25, 0.5, 0.75, 1: a value goes to the nearest level), 5^6 = 15 625
// cells.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "qd/types.h"

namespace ruda {

enum class HandCodedSpace { kDutyFactor, kBodyOrientation };
inline constexpr int kGridLevels = 5;
inline constexpr long kGridCells = 15625;  // 5^6

const char* space_name(HandCodedSpace space);  // "duty_factor", "body_orientation"

// the six coordinates of an elite in the space (from Individual::features)
std::array<double, 6> space_coordinates(HandCodedSpace space, const Individual& elite);

// the cell of six coordinates in [0, 1]: sum of level_k * 5^(5-k)
long grid_cell(const std::array<double, 6>& coordinates);

// where a cell is drawn in the nested 2-D layout of a 6-D grid: dimensions (1, 2) pick the
// outer 5 x 5 block, (3, 4) the middle, (5, 6) the inner cell: a 125 x 125 picture
std::array<int, 2> nested_position(long cell);

// the best score in each cell of the space over the elites (scores: one per elite, higher
// better); cells with no elite are absent from the picture (NaN)
std::vector<double> best_score_per_cell(HandCodedSpace space, const std::vector<Individual>& elites,
                                        const std::vector<double>& scores);

// the share of the space's cells holding an elite with score >= f, for each f of thresholds
std::vector<double> coverage_curve(const std::vector<double>& best_per_cell,
                                   const std::vector<double>& thresholds);

}  // namespace ruda
