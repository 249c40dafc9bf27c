// A run's checkpoint: everything that shapes its future, in one file written atomically.
//
// Holds the loop's counters, the generator's state, the archive (elites and their exact
// descriptors), the threshold, the relevance buffer, the encoder's weights, Adam state and
// feature scaling, the length of progress.csv at that point, and the latest scores. The file ends
// with an FNV-1a checksum of everything before it, so a damaged file is refused, never half-read.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qd/nn/conv_autoencoder.h"
#include "qd/qd_loop.h"
#include "qd/types.h"

namespace ruda {

struct CheckpointData {
  std::string config_json;  // the run's resolved config, to refuse a foreign checkpoint
  QdLoop::Counters counters;
  std::string rng_state;
  double threshold = 0;
  std::vector<Individual> elites;
  RowMatrix descriptors;
  std::size_t buffer_next = 0;
  std::vector<Individual> buffer_members;
  RowMatrix buffer_descriptors;
  bool encoder_trained = false;
  std::optional<ConvAutoEncoder::State> encoder;
  std::uint64_t progress_bytes = 0;
  double task_score = 0, container_score = 0;
  double wall_s = 0, evaluation_s = 0;
};

// the checkpoint's bytes (checksum included)
std::string encode_checkpoint(const CheckpointData& data);

// throws std::runtime_error naming `source` for a truncated, damaged or foreign file
CheckpointData decode_checkpoint(const std::string& bytes, const std::string& source);

}  // namespace ruda
