#include "engine/mpi/mpi_messages.h"

#include <fstream>
#include <sstream>
#include <type_traits>

#include "engine/util/binary_io.h"
#include "engine/util/file_read.h"

namespace ruda {
namespace {

// a result's every field is encoded below: a new field must be added there (and to the
// round-trip test) before this size is updated (libstdc++'s layout)
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(EvaluationResult) == 4616, "EvaluationResult changed: update its encoding");
#endif

// the first 8 bytes of every message: kind and protocol version ("RUDAPI04": setup carries the
// episode's length, chunks the hold time, results their evaluations' wall time, poses their
// up_z and results their airborne share)
constexpr std::uint64_t magic(char kind) {
  return 0x3430495041445552ull ^ static_cast<std::uint64_t>(static_cast<unsigned char>(kind));
}

// a message: its magic, then BinaryWriter's layout, built in one string sized up front and moved
// out, so that a message is copied once, into place
class MessageWriter : public BinaryWriter {
 public:
  MessageWriter(char kind, std::size_t size) {
    reserve(size);
    value(magic(kind));
  }
};

constexpr std::size_t kHeaderBytes = 64;  // at least a message's magic, counts and numbers

void expect(BinaryReader& r, char kind, const char* name) {
  if (r.value<std::uint64_t>() != magic(kind)) {
    r.fail(std::string("not a ") + name + " message of this version of ruda");
  }
}

void finish(const BinaryReader& r, const std::string& bytes) {
  if (r.position() != bytes.size()) r.fail("trailing bytes");
}

template <std::size_t N>
void write_fixed(MessageWriter& w, const std::array<double, N>& a) {
  w.array(a.data(), N);
}

// straight into the array: no vector allocated per field
template <std::size_t N>
void read_fixed(BinaryReader& r, std::array<double, N>& a) {
  if (r.value<std::uint64_t>() != N) r.fail("an array of the wrong length");
  a = r.value<std::array<double, N>>();
}

void write_pose(MessageWriter& w, const Pose& p) {
  for (double x : {p.x, p.y, p.z, p.roll, p.pitch, p.yaw, p.up_z}) w.value(x);
}

Pose read_pose(BinaryReader& r) {
  Pose p;
  for (double* x : {&p.x, &p.y, &p.z, &p.roll, &p.pitch, &p.yaw, &p.up_z}) *x = r.value<double>();
  return p;
}

void write_result(MessageWriter& w, const EvaluationResult& e) {
  w.value(e.index);
  w.value(static_cast<std::uint8_t>(e.status));
  w.text(e.reason);
  write_fixed(w, e.streams);
  write_pose(w, e.final_pose);
  write_pose(w, e.final_pose_initial);
  write_fixed(w, e.duty_factor);
  write_fixed(w, e.body_orientation);
  w.value(e.max_joint_speed);
  w.value(e.max_joint_torque);
  w.value(e.steps);
  w.value(e.mean_contacts);
  w.value(e.airborne);
}

void read_result(BinaryReader& r, EvaluationResult& e) {
  e.index = r.value<std::int64_t>();
  const auto status = r.value<std::uint8_t>();
  if (status > static_cast<std::uint8_t>(Status::kSimulatorError)) r.fail("an unknown status");
  e.status = static_cast<Status>(status);
  e.reason = r.text();
  read_fixed(r, e.streams);
  e.final_pose = read_pose(r);
  e.final_pose_initial = read_pose(r);
  read_fixed(r, e.duty_factor);
  read_fixed(r, e.body_orientation);
  e.max_joint_speed = r.value<double>();
  e.max_joint_torque = r.value<double>();
  e.steps = r.value<std::int64_t>();
  e.mean_contacts = r.value<double>();
  e.airborne = r.value<double>();
}

}  // namespace

std::uint64_t model_file_hash(const std::string& path) {
  const std::optional<std::string> bytes = read_file_if_readable(path);
  return bytes ? fnv1a(bytes->data(), bytes->size()) : 0;
}

std::string encode_setup(const SetupMessage& m) {
  MessageWriter w('S', kHeaderBytes + m.model_path.size());
  w.value(m.session);
  w.text(m.model_path);
  w.value(m.model_hash);
  w.value(m.timestep);
  w.value(m.episode_seconds);
  return w.take();
}

SetupMessage decode_setup(const std::string& bytes, const std::string& source) {
  BinaryReader r(bytes, source, "MPI message");
  expect(r, 'S', "setup");
  SetupMessage m;
  m.session = r.value<std::uint64_t>();
  m.model_path = r.text();
  m.model_hash = r.value<std::uint64_t>();
  m.timestep = r.value<double>();
  m.episode_seconds = r.value<double>();
  finish(r, bytes);
  return m;
}

std::string encode_ready(const ReadyMessage& m) {
  MessageWriter w('R', kHeaderBytes + m.host.size() + m.error.size());
  w.value(m.session);
  w.value(m.threads);
  w.text(m.host);
  w.text(m.error);
  return w.take();
}

ReadyMessage decode_ready(const std::string& bytes, const std::string& source) {
  BinaryReader r(bytes, source, "MPI message");
  expect(r, 'R', "ready");
  ReadyMessage m;
  m.session = r.value<std::uint64_t>();
  m.threads = r.value<std::int32_t>();
  m.host = r.text();
  m.error = r.text();
  finish(r, bytes);
  return m;
}

std::string encode_chunk(std::uint64_t session, std::uint64_t batch, std::int64_t first_index,
                         double hold_s, std::span<const Genome> genomes) {
  std::size_t size = kHeaderBytes;
  for (const Genome& g : genomes) size += sizeof(std::uint64_t) + g.size() * sizeof(double);
  MessageWriter w('C', size);
  w.value(session);
  w.value(batch);
  w.value(first_index);
  w.value(hold_s);
  w.value<std::uint64_t>(genomes.size());
  for (const Genome& g : genomes) w.array(g.data(), g.size());
  return w.take();
}

ChunkMessage decode_chunk(const std::string& bytes, const std::string& source) {
  BinaryReader r(bytes, source, "MPI message");
  expect(r, 'C', "chunk");
  ChunkMessage m;
  m.session = r.value<std::uint64_t>();
  m.batch = r.value<std::uint64_t>();
  m.first_index = r.value<std::int64_t>();
  m.hold_s = r.value<double>();
  const auto n = r.value<std::uint64_t>();
  // each genome takes at least its length's 8 bytes: a bound before anything is allocated
  if (n > (bytes.size() - r.position()) / 8) r.fail("more genomes than bytes");
  m.genomes.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) m.genomes.push_back(r.vector<double>());
  finish(r, bytes);
  return m;
}

std::string encode_results(std::uint64_t session, std::uint64_t batch, double busy_s,
                           double evaluation_s, std::span<const EvaluationResult> results) {
  std::size_t size = kHeaderBytes;
  for (const EvaluationResult& e : results) size += sizeof e + e.reason.size();  // > its bytes
  MessageWriter w('E', size);
  w.value(session);
  w.value(batch);
  w.value(busy_s);
  w.value(evaluation_s);
  w.value<std::uint64_t>(results.size());
  for (const EvaluationResult& e : results) write_result(w, e);
  return w.take();
}

ResultsMessage decode_results(const std::string& bytes, const std::string& source) {
  ResultsMessage m;
  decode_results_into(bytes, source, m);
  return m;
}

void decode_results_into(const std::string& bytes, const std::string& source, ResultsMessage& m) {
  BinaryReader r(bytes, source, "MPI message");
  expect(r, 'E', "results");
  m.session = r.value<std::uint64_t>();
  m.batch = r.value<std::uint64_t>();
  m.busy_s = r.value<double>();
  m.evaluation_s = r.value<double>();
  const auto n = r.value<std::uint64_t>();
  // each result holds at least its streams' bytes: a bound before anything is allocated
  if (n > (bytes.size() - r.position()) / sizeof(EvaluationResult::streams)) {
    r.fail("more results than bytes");
  }
  m.results.reserve(m.results.size() + n);
  for (std::uint64_t i = 0; i < n; ++i) read_result(r, m.results.emplace_back());
  finish(r, bytes);
}

}  // namespace ruda
