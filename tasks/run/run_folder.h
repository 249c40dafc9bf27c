// What a run writes to its folder, for numpy and pandas.
//
//   config.json      every parameter, resolved
//   progress.csv     one row per iteration (PROGRESS_COLUMNS)
//   checkpoint.bin   the latest checkpoint (checkpoint.h)
//   summary.json     the final figures (scores, sizes, counts, throughput, versions, the robot
//                    revision and leg_joint_signs)
//   archive/         the final archive: one .npy per field, index.json describing them, and
//                    archive.csv with the scalar columns
// Every file but progress.csv is written atomically (temporary file, then rename); progress.csv
// is appended one whole line per write and cut back to the checkpoint's length on resume.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "qd/archive.h"
#include "qd/relevance.h"
#include "qd/types.h"

namespace ruda {

// the header line of progress.csv (with its newline)
const std::string& progress_header();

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

// results/NAME-YYYYmmdd-HHMMSS (local time), with -2, -3, ... appended while that exists
std::string timestamped_folder(const std::string& name);

// writes text to dir/name atomically
void write_run_file(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace ruda
