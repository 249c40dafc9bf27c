#include "engine/mpi/mpi_messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "engine/util/binary_io.h"

namespace ruda {
namespace {

// bit-for-bit equality: NaN payloads and the sign of zero must survive too
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <std::size_t N>
void expect_same(const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << "element " << i;
}

void expect_same(const Pose& a, const Pose& b) {
  expect_same(std::array<double, 6>{a.x, a.y, a.z, a.roll, a.pitch, a.yaw},
              std::array<double, 6>{b.x, b.y, b.z, b.roll, b.pitch, b.yaw});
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
  e.final_pose = {1.5, -2.25, 0.125, 0.1, -0.2, 3.0};
  e.final_pose_initial = {-1.5, 2.25, -0.125, -0.1, 0.2, -3.0};
  for (int l = 0; l < kLegs; ++l) e.duty_factor[l] = 0.1 * (l + 1) + index;
  for (int k = 0; k < 6; ++k) e.body_orientation[k] = 0.01 * (k + 3) - index;
  e.max_joint_speed = 5.0 - 0.125 * index;
  e.max_joint_torque = 4.0 - 0.25 * index;
  e.steps = 600 + index;
  e.mean_contacts = 3.75 + index;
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
  const std::string bytes = encode_results(7, 11, 0.25, sent);
  const ResultsMessage m = decode_results(bytes, "test");
  EXPECT_EQ(m.session, 7u);
  EXPECT_EQ(m.batch, 11u);
  EXPECT_EQ(m.busy_s, 0.25);
  ASSERT_EQ(m.results.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) expect_same(sent[i], m.results[i]);
}

TEST(MpiMessagesTest, ChunksRoundTripGenomesOfAnyLength) {
  // genomes of the wrong length are the evaluator's to reject, so they must arrive as they were
  std::vector<Genome> genomes = {Genome(308, 0.5), Genome{}, Genome{1.0, -0.0, std::nan("")},
                                 Genome(1000, -1.0)};
  genomes[0][17] = 1e-300;
  const ChunkMessage m = decode_chunk(encode_chunk(3, 9, 120, genomes), "test");
  EXPECT_EQ(m.session, 3u);
  EXPECT_EQ(m.batch, 9u);
  EXPECT_EQ(m.first_index, 120);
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
      decode_setup(encode_setup({5, "/models/hexapod.xml", 0xabcdef, 0.002}), "t");
  EXPECT_EQ(s.session, 5u);
  EXPECT_EQ(s.model_path, "/models/hexapod.xml");
  EXPECT_EQ(s.model_hash, 0xabcdefu);
  EXPECT_EQ(s.timestep, 0.002);
  const ReadyMessage r = decode_ready(encode_ready({5, 16, "node07", "no such file"}), "t");
  EXPECT_EQ(r.session, 5u);
  EXPECT_EQ(r.threads, 16);
  EXPECT_EQ(r.host, "node07");
  EXPECT_EQ(r.error, "no such file");
}

// every prefix of a message is refused with an error naming its source, never read past
TEST(MpiMessagesTest, TruncatedMessagesAreRefused) {
  const std::string results = encode_results(1, 1, 0, std::vector{full_result(0, Status::kValid)});
  for (std::size_t n = 0; n < results.size(); n += n < 64 ? 1 : 97) {
    try {
      decode_results(results.substr(0, n), "MPI rank 4");
      ADD_FAILURE() << "a results message cut at " << n << " bytes was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("MPI rank 4: corrupt MPI message"), std::string::npos)
          << e.what();
    }
  }
  const std::string chunk = encode_chunk(1, 1, 0, std::vector<Genome>{Genome(308, 0.1)});
  for (std::size_t n = 0; n < chunk.size(); ++n) {
    EXPECT_THROW(decode_chunk(chunk.substr(0, n), "rank 0"), std::runtime_error) << n;
  }
}

TEST(MpiMessagesTest, OtherKindsTrailingBytesAndHugeCountsAreRefused) {
  const std::string chunk = encode_chunk(1, 1, 0, std::vector<Genome>{Genome(3, 0.1)});
  EXPECT_THROW(decode_results(chunk, "t"), std::runtime_error);
  EXPECT_THROW(decode_setup(chunk, "t"), std::runtime_error);
  EXPECT_THROW(decode_chunk(chunk + "x", "t"), std::runtime_error);

  // a count of 2^60 genomes in a short message: refused before anything is allocated
  std::string huge = chunk;
  const std::uint64_t count = 1ull << 60;
  std::memcpy(huge.data() + 32, &count, sizeof count);  // magic, session, batch, first index
  EXPECT_THROW(decode_chunk(huge, "t"), std::runtime_error);

  // a status beyond the known ones
  std::string bad = encode_results(1, 1, 0, std::vector{full_result(0, Status::kValid)});
  bad[8 * 5 + 8] = 42;  // magic, session, batch, busy, count, then the index: the status byte
  EXPECT_THROW(decode_results(bad, "t"), std::runtime_error);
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
