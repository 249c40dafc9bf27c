// RUDA's task solver: uses the archive to solve a downstream task and says which elites it used.
#pragma once

#include <vector>

#include "qd/archive.h"
#include "qd/rng.h"

namespace ruda {

class TaskSolver {
 public:
  virtual ~TaskSolver() = default;
  // the slots of the elites used, in order of use (a slot may repeat); any random draw (a goal,
  // say) comes from rng
  virtual std::vector<std::size_t> solve(const Archive& archive, Rng& rng) const = 0;
};

}  // namespace ruda
