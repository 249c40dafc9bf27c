// What the MPI coordinator and its workers say to each other, as bytes. Pure encoding, no MPI:
// it is built and tested without it.
//
// coordinator -> worker: kSetup (a model to load), kChunk (genomes to evaluate), kShutdown
// worker -> coordinator: kReady (model loaded, its thread count) or kFailed (why not),
//                        kResults (finished evaluations, in completion order)
// every message but kShutdown carries the session it belongs to, so that results of an
// abandoned session are recognised and dropped
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/evaluation.h"

namespace ruda {

enum MpiTag : int {
  kSetupTag = 1,
  kReadyTag = 2,
  kFailedTag = 3,
  kChunkTag = 4,
  kResultsTag = 5,
  kShutdownTag = 6,
};

// load this model for session `session`; the worker checks its copy of the file against
// model_hash (FNV-1a of the file's bytes), so that every rank simulates the same robot
struct SetupMessage {
  std::uint64_t session = 0;
  std::string model_path;  // absolute
  std::uint64_t model_hash = 0;
  double timestep = 0;  // 0: the model's own (see make_episode_plan)
  // 0: the full episode; shorter: every episode cut to this (ruda bench --mpi --episode-seconds)
  double episode_seconds = 0;
};

// the worker's answer to kSetup: ready with `threads` simulation threads, or failed (`error`)
struct ReadyMessage {
  std::uint64_t session = 0;
  std::int32_t threads = 0;
  std::string host;
  std::string error;  // kFailed only
};

// genomes to evaluate; result i carries index first_index + i. hold_s: how long the worker may
// gather finished evaluations into one message (it sends at once when it runs out of genomes)
struct ChunkMessage {
  std::uint64_t session = 0;
  std::uint64_t batch = 0;
  std::int64_t first_index = 0;
  double hold_s = 0;
  std::vector<Genome> genomes;
};

// finished evaluations; busy_s is the CPU time of the worker's communicating thread since setup
// (encoding, decoding, MPI calls, polling), for the overhead figures; evaluation_s the wall time
// its threads spent on these evaluations, from which rank 0 paces the work
struct ResultsMessage {
  std::uint64_t session = 0;
  std::uint64_t batch = 0;
  double busy_s = 0;
  double evaluation_s = 0;
  std::vector<EvaluationResult> results;
};

// FNV-1a of a file's bytes; 0 when it cannot be read
std::uint64_t model_file_hash(const std::string& path);

std::string encode_setup(const SetupMessage& m);
std::string encode_ready(const ReadyMessage& m);
std::string encode_chunk(std::uint64_t session, std::uint64_t batch, std::int64_t first_index,
                         double hold_s, std::span<const Genome> genomes);
std::string encode_results(std::uint64_t session, std::uint64_t batch, double busy_s,
                           double evaluation_s, std::span<const EvaluationResult> results);

// decoders throw std::runtime_error naming `source` (e.g. "MPI rank 2") for bytes that are
// truncated, too long, of another kind or of another protocol version
SetupMessage decode_setup(const std::string& bytes, const std::string& source);
ReadyMessage decode_ready(const std::string& bytes, const std::string& source);
ChunkMessage decode_chunk(const std::string& bytes, const std::string& source);
ResultsMessage decode_results(const std::string& bytes, const std::string& source);
// the same into m, its results appended to those m.results holds: a vector reused for many
// messages allocates nothing once grown. on an error m.results may hold part of the message
void decode_results_into(const std::string& bytes, const std::string& source, ResultsMessage& m);

}  // namespace ruda
