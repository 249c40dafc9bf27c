// Which elites of a stored archive to look at (ruda render --select):
//
//   best        the elite with the best task score (elite_task_score)
//   top:K       the K best by task score, best first (ties: lower row first)
//   index:I,J   rows I, J, ... of the archive files (0-based), in the order given
//   buffer      the elites in the relevance buffer, best task score first
//   random:K    K distinct rows drawn with the seed, in the order drawn
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tasks/hexapod/qd_tasks.h"
#include "tasks/run/archive_folder.h"

namespace ruda {

struct EliteSelection {
  enum class Kind { kTop, kIndex, kBuffer, kRandom };
  Kind kind = Kind::kTop;
  std::size_t count = 1;          // top and random
  std::vector<std::size_t> rows;  // index
};

// parses a --select value; throws std::invalid_argument naming what is wrong
EliteSelection parse_elite_selection(const std::string& spec);

// the archive rows a selection names; throws std::invalid_argument for an empty selection (an
// empty archive, no buffer) or a row beyond the archive
std::vector<std::size_t> select_elites(const EliteSelection& selection,
                                       const ArchiveRecords& archive, TaskKind task,
                                       std::uint64_t seed);

}  // namespace ruda
