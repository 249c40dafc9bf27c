// A run's final archive as files, for numpy and pandas: archive/ holds one .npy per field,
// index.json describing them, and archive.csv with the scalar columns; each file written
// atomically. The run folder around it: run_folder.h.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "qd/archive.h"
#include "qd/relevance.h"
#include "qd/types.h"

namespace ruda {

// writes archive/ under dir: genomes, descriptors, fitness, poses, duty factor, body
// orientation, observations, ids, buffer membership, the buffer's descriptors
void write_archive_folder(const std::string& dir, const Archive& archive,
                          const RelevanceBuffer* buffer);

// an archive read back from a run folder: the elites in row order (genome, observation,
// features, fitness, id), their descriptors, and which are in the relevance buffer
struct ArchiveRecords {
  std::vector<Individual> elites;
  RowMatrix descriptors;        // (elites x d)
  std::vector<bool> in_buffer;  // (elites)
  // the relevance buffer's own descriptors, members no longer in the archive included (0 rows:
  // the run has no buffer, or it is empty)
  RowMatrix buffer_descriptors;
};

// reads dir/archive/ as write_archive_folder wrote it; throws std::runtime_error naming what is
// missing or inconsistent (no archive/ at all: the run has not finished)
ArchiveRecords read_archive_folder(const std::string& dir);

}  // namespace ruda
