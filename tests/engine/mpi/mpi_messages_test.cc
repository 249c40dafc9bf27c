#include "engine/mpi/mpi_messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "engine/controller.h"
#include "engine/episode.h"
#include "engine/mpi/make_evaluator.h"
#include "engine/util/binary_io.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

// bit-for-bit equality: NaN payloads and the sign of zero must survive too
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <std::size_t N>
void expect_same(const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << "element " << i;
}

void expect_same(const Pose& a, const Pose& b) {
  expect_same(std::array<double, 7>{a.x, a.y, a.z, a.roll, a.pitch, a.yaw, a.up_z},
              std::array<double, 7>{b.x, b.y, b.z, b.roll, b.pitch, b.yaw, b.up_z});
}

// every field set, to values no default could produce
EvaluationResult full_result(std::int64_t index, Status status) {
  EvaluationResult e;
  e.index = index;
  e.status = status;
  e.reason = status == Status::kValid ? "" : "reason with \"quotes\", a\nnewline and \xc3\xa9";
  for (std::size_t i = 0; i < e.streams.size(); ++i) e.streams[i] = std::sin(1.0 + i) * 1e3;
  e.streams[7] = -0.0;
  e.streams[8] = std::numeric_limits<double>::quiet_NaN();
  e.streams[9] = std::numeric_limits<double>::infinity();
  e.streams[10] = std::numeric_limits<double>::denorm_min();
  std::uint64_t payload = 0x7ff8dead0000beefull;  // a NaN with a payload
  std::memcpy(&e.streams[11], &payload, sizeof payload);
  e.final_pose = {1.5, -2.25, 0.125, 0.1, -0.2, 3.0, -0.75};
  e.final_pose_initial = {-1.5, 2.25, -0.125, -0.1, 0.2, -3.0, 0.625};
  for (int l = 0; l < kLegs; ++l) e.duty_factor[l] = 0.1 * (l + 1) + index;
  for (int k = 0; k < 6; ++k) e.body_orientation[k] = 0.01 * (k + 3) - index;
  e.max_joint_speed = 5.0 - 0.125 * index;
  e.max_joint_torque = 4.0 - 0.25 * index;
  e.steps = 600 + index;
  e.mean_contacts = 3.75 + index;
  e.airborne = 0.375 + 0.125 * index;
  return e;
}

void expect_same(const EvaluationResult& a, const EvaluationResult& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reason, b.reason);
  expect_same(a.streams, b.streams);
  expect_same(a.final_pose, b.final_pose);
  expect_same(a.final_pose_initial, b.final_pose_initial);
  expect_same(a.duty_factor, b.duty_factor);
  expect_same(a.body_orientation, b.body_orientation);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(same_bits(a.mean_contacts, b.mean_contacts));
  EXPECT_TRUE(same_bits(a.airborne, b.airborne));
  EXPECT_TRUE(same_bits(a.max_joint_speed, b.max_joint_speed));
  EXPECT_TRUE(same_bits(a.max_joint_torque, b.max_joint_torque));
}

TEST(MpiMessagesTest, ResultsRoundTripEveryFieldOfEveryStatus) {
  std::vector<EvaluationResult> sent;
  const Status statuses[] = {
      Status::kValid,     Status::kBadGenome,        Status::kNumericalFailure,
      Status::kFlyingOff, Status::kCapacityExceeded, Status::kSimulatorError};
  std::int64_t index = 40;
  for (Status s : statuses) sent.push_back(full_result(index++, s));
  const std::string bytes = encode_results(7, 11, 0.25, 1.5, sent);
  const ResultsMessage m = decode_results(bytes, "test");
  EXPECT_EQ(m.session, 7u);
  EXPECT_EQ(m.batch, 11u);
  EXPECT_EQ(m.busy_s, 0.25);
  EXPECT_EQ(m.evaluation_s, 1.5);
  ASSERT_EQ(m.results.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) expect_same(sent[i], m.results[i]);
}

// rank 0 decodes every message into one vector: results are appended after those it holds
TEST(MpiMessagesTest, ResultsAreAppendedToThoseAlreadyDecoded) {
  ResultsMessage m;
  decode_results_into(encode_results(1, 2, 0.5, 0.1, std::vector{full_result(3, Status::kValid)}),
                      "test", m);
  const std::vector<EvaluationResult> second = {full_result(8, Status::kFlyingOff),
                                                full_result(9, Status::kBadGenome)};
  decode_results_into(encode_results(1, 3, 0.75, 0.2, second), "test", m);
  EXPECT_EQ(m.batch, 3u);
  EXPECT_EQ(m.busy_s, 0.75);
  EXPECT_EQ(m.evaluation_s, 0.2);
  ASSERT_EQ(m.results.size(), 3u);
  expect_same(full_result(3, Status::kValid), m.results[0]);
  expect_same(second[0], m.results[1]);
  expect_same(second[1], m.results[2]);
}

TEST(MpiMessagesTest, ChunksRoundTripGenomesOfAnyLength) {
  // genomes of the wrong length are the evaluator's to reject, so they must arrive as they were
  std::vector<Genome> genomes = {Genome(308, 0.5), Genome{}, Genome{1.0, -0.0, std::nan("")},
                                 Genome(1000, -1.0)};
  genomes[0][17] = 1e-300;
  const ChunkMessage m = decode_chunk(encode_chunk(3, 9, 120, 0.004, genomes), "test");
  EXPECT_EQ(m.session, 3u);
  EXPECT_EQ(m.batch, 9u);
  EXPECT_EQ(m.first_index, 120);
  EXPECT_EQ(m.hold_s, 0.004);
  ASSERT_EQ(m.genomes.size(), genomes.size());
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    ASSERT_EQ(m.genomes[g].size(), genomes[g].size());
    for (std::size_t i = 0; i < genomes[g].size(); ++i) {
      EXPECT_TRUE(same_bits(m.genomes[g][i], genomes[g][i]));
    }
  }
}

TEST(MpiMessagesTest, SetupAndReadyRoundTrip) {
  const SetupMessage s =
      decode_setup(encode_setup({5, "/models/hexapod.xml", 0xabcdef, 0.002, 0.25}), "t");
  EXPECT_EQ(s.session, 5u);
  EXPECT_EQ(s.model_path, "/models/hexapod.xml");
  EXPECT_EQ(s.model_hash, 0xabcdefu);
  EXPECT_EQ(s.timestep, 0.002);
  EXPECT_EQ(s.episode_seconds, 0.25);
  const ReadyMessage r = decode_ready(encode_ready({5, 16, "node07", "no such file"}), "t");
  EXPECT_EQ(r.session, 5u);
  EXPECT_EQ(r.threads, 16);
  EXPECT_EQ(r.host, "node07");
  EXPECT_EQ(r.error, "no such file");
}

// every prefix of a message is refused with an error naming its source, never read past
TEST(MpiMessagesTest, TruncatedMessagesAreRefused) {
  const std::string results =
      encode_results(1, 1, 0, 0, std::vector{full_result(0, Status::kValid)});
  for (std::size_t n = 0; n < results.size(); n += n < 64 ? 1 : 97) {
    try {
      decode_results(results.substr(0, n), "MPI rank 4");
      ADD_FAILURE() << "a results message cut at " << n << " bytes was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("MPI rank 4: corrupt MPI message"), std::string::npos)
          << e.what();
    }
  }
  const std::string chunk = encode_chunk(1, 1, 0, 0, std::vector<Genome>{Genome(308, 0.1)});
  for (std::size_t n = 0; n < chunk.size(); ++n) {
    EXPECT_THROW(decode_chunk(chunk.substr(0, n), "rank 0"), std::runtime_error) << n;
  }
}

TEST(MpiMessagesTest, OtherKindsTrailingBytesAndHugeCountsAreRefused) {
  const std::string chunk = encode_chunk(1, 1, 0, 0, std::vector<Genome>{Genome(3, 0.1)});
  EXPECT_THROW(decode_results(chunk, "t"), std::runtime_error);
  EXPECT_THROW(decode_setup(chunk, "t"), std::runtime_error);
  EXPECT_THROW(decode_chunk(chunk + "x", "t"), std::runtime_error);

  // a count of 2^60 genomes in a short message: refused before anything is allocated
  std::string huge = chunk;
  const std::uint64_t count = 1ull << 60;
  std::memcpy(huge.data() + 40, &count, sizeof count);  // magic, session, batch, index, hold
  EXPECT_THROW(decode_chunk(huge, "t"), std::runtime_error);

  // and of 2^60 results: decode_results_into reserves room for the count, but only once the
  // bytes could hold that many
  std::string many = encode_results(1, 1, 0, 0, std::vector{full_result(0, Status::kValid)});
  std::memcpy(many.data() + 40, &count, sizeof count);  // magic, session, batch, busy, evaluation
  EXPECT_THROW(decode_results(many, "t"), std::runtime_error);

  // a status beyond the known ones
  std::string bad = encode_results(1, 1, 0, 0, std::vector{full_result(0, Status::kValid)});
  bad[8 * 6 + 8] = 42;  // magic, session, batch, busy, evaluation, count, index: the status byte
  EXPECT_THROW(decode_results(bad, "t"), std::runtime_error);
}

// ruda bench --mpi --episode-seconds: whole steps, at least one, never longer than the episode
TEST(MpiMessagesTest, ShortenedEpisodesKeepWholeStepsAndOnlyEverShorten) {
  const EpisodePlan full = make_episode_plan(testing::hexapod_model());
  const auto steps_for = [&](double seconds) {
    EpisodePlan p = full;
    shorten_episodes(p, seconds);
    return p.total_steps;
  };
  EXPECT_EQ(steps_for(0), full.total_steps);
  EXPECT_EQ(steps_for(kEpisodeSeconds), full.total_steps);
  EXPECT_EQ(steps_for(10), full.total_steps);
  EXPECT_EQ(steps_for(0.1), std::lround(0.1 / full.timestep));
  EXPECT_EQ(steps_for(1e-9), 1);

  // a shortened episode is the full one's beginning: the same states, fewer of them
  EpisodePlan shorter = full;
  shorten_episodes(shorter, 0.5);
  const Genome g(kGenomeSize, 0.3);
  DataPtr d = make_data(testing::hexapod_model());
  const EvaluationResult a = run_episode(testing::hexapod_model(), shorter, d.get(), g, 0);
  ASSERT_TRUE(a.valid()) << a.reason;
  EXPECT_EQ(a.steps, shorter.total_steps);
  const EvaluationResult b = run_episode(testing::hexapod_model(), full, d.get(), g, 0);
  for (int s = 0; s < kStreams; ++s) {
    for (int t = 0; t < shorter.total_steps / shorter.record_every; ++t) {
      EXPECT_TRUE(same_bits(a.streams[s * kSamples + t], b.streams[s * kSamples + t]));
    }
  }
}

TEST(MpiMessagesTest, ModelFileHashSeesEveryByte) {
  const std::string path = ::testing::TempDir() + "/ruda_hash_test.xml";
  std::ofstream(path) << "<mujoco/>";
  const std::uint64_t a = model_file_hash(path);
  std::ofstream(path) << "<mujoco/ >";
  EXPECT_NE(a, model_file_hash(path));
  EXPECT_EQ(model_file_hash("/no/such/file.xml"), 0u);
}

}  // namespace
}  // namespace ruda
