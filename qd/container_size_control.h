// Container size control (AURORA): the threshold l follows the archive's size toward a target.
//
// After every iteration  l <- l (1 - alpha (N_target - N)),  the factor clamped to [0.5, 2] so
// that a small target or a large alpha cannot make l negative or explode in one step. Every
// refill_period iterations the archive is emptied and every elite re-added with l (1 - epsilon),
// as the lab's code does (the QD loop's refill), which removes the surplus when l has grown. The
// initial l is 0.5 (V / N_target)^(1/d) with V the volume of the descriptors' bounding box; the
// QD loop also uses the rule's change to rescale l at encoder updates of raw latents.
#pragma once

#include <cstddef>

#include "qd/types.h"

namespace ruda {

struct SizeControlConfig {
  std::size_t target = 5000;  // N_target (1500 for navigation)
  double alpha = 5e-6;        // the lab swept 5e-8 ... 5e-2
  int refill_period = 10;     // T_C, iterations between refills
};

// l after one iteration that ended with `size` elites
double next_threshold(double l, std::size_t size, const SizeControlConfig& config);

// 0.5 (V / target)^(1/d) over the rows of descriptors; extents below 1e-9 count as 1e-9
double initial_threshold(const RowMatrix& descriptors, std::size_t target);

// true when iteration (counted from 0) ends with a refill
inline bool refill_due(int iteration, const SizeControlConfig& config) {
  return config.refill_period > 0 && (iteration + 1) % config.refill_period == 0;
}

}  // namespace ruda
