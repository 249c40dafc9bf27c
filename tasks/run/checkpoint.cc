#include "tasks/run/checkpoint.h"

#include <array>

#include "engine/util/binary_io.h"

namespace ruda {
namespace {

constexpr char kMagic[8] = {'R', 'U', 'D', 'A', 'C', 'K', 'P', '1'};

void write_individual(BinaryWriter& w, const Individual& i) {
  w.value(i.id);
  w.value(i.fitness);
  w.vector(i.genome);
  w.vector(i.observation);
  w.vector(i.features);
  w.array(i.hand_descriptor.data(), static_cast<std::size_t>(i.hand_descriptor.size()));
}

Individual read_individual(BinaryReader& r) {
  Individual i;
  i.id = r.value<std::int64_t>();
  i.fitness = r.value<double>();
  i.genome = r.vector<double>();
  i.observation = r.vector<double>();
  i.features = r.vector<double>();
  std::vector<double> hand = r.vector<double>();
  i.hand_descriptor =
      Eigen::Map<Eigen::VectorXd>(hand.data(), static_cast<Eigen::Index>(hand.size()));
  return i;
}

void write_individuals(BinaryWriter& w, const std::vector<Individual>& v) {
  w.value<std::uint64_t>(v.size());
  for (const auto& i : v) write_individual(w, i);
}

std::vector<Individual> read_individuals(BinaryReader& r) {
  const auto n = r.value<std::uint64_t>();
  std::vector<Individual> v;
  for (std::uint64_t k = 0; k < n; ++k) v.push_back(read_individual(r));
  return v;
}

}  // namespace

std::string encode_checkpoint(const CheckpointData& d) {
  BinaryWriter w;
  w.value(kMagic);
  w.text(d.config_json);
  w.value(d.counters.iteration);
  w.value(d.counters.evaluations);
  w.value(d.counters.invalid);
  w.value(d.counters.next_id);
  w.text(d.rng_state);
  w.value(d.threshold);
  write_individuals(w, d.elites);
  w.matrix(d.descriptors);
  w.value<std::uint64_t>(d.buffer_next);
  write_individuals(w, d.buffer_members);
  w.matrix(d.buffer_descriptors);
  w.value<std::uint8_t>(d.encoder_trained);
  w.value<std::uint8_t>(d.encoder.has_value());
  if (d.encoder) {
    w.matrix(d.encoder->params);
    w.matrix(d.encoder->adam_m);
    w.matrix(d.encoder->adam_v);
    w.value(d.encoder->adam_t);
    w.matrix(d.encoder->scaling.mean);
    w.matrix(d.encoder->scaling.scale);
  }
  w.value(d.progress_bytes);
  w.value(d.task_score);
  w.value(d.container_score);
  w.value(d.wall_s);
  w.value(d.evaluation_s);
  std::string bytes = w.bytes();
  const std::uint64_t sum = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes;
}

CheckpointData decode_checkpoint(const std::string& bytes, const std::string& source) {
  if (bytes.size() < sizeof(kMagic) + 8 ||
      bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error(source + ": not a ruda checkpoint");
  }
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != fnv1a(bytes.data(), bytes.size() - 8)) {
    throw std::runtime_error(source + ": corrupt checkpoint (checksum mismatch)");
  }
  const std::string body = bytes.substr(0, bytes.size() - 8);
  BinaryReader r(body, source);
  CheckpointData d;
  r.value<std::array<char, 8>>();
  d.config_json = r.text();
  d.counters.iteration = r.value<int>();
  d.counters.evaluations = r.value<long>();
  d.counters.invalid = r.value<long>();
  d.counters.next_id = r.value<std::int64_t>();
  d.rng_state = r.text();
  d.threshold = r.value<double>();
  d.elites = read_individuals(r);
  d.descriptors = r.matrix<RowMatrix>();
  d.buffer_next = r.value<std::uint64_t>();
  d.buffer_members = read_individuals(r);
  d.buffer_descriptors = r.matrix<RowMatrix>();
  d.encoder_trained = r.value<std::uint8_t>() != 0;
  if (r.value<std::uint8_t>() != 0) {
    ConvAutoEncoder::State s;
    s.params = r.matrix<Eigen::VectorXf>();
    s.adam_m = r.matrix<Eigen::VectorXf>();
    s.adam_v = r.matrix<Eigen::VectorXf>();
    s.adam_t = r.value<long>();
    s.scaling.mean = r.matrix<Eigen::VectorXd>();
    s.scaling.scale = r.matrix<Eigen::VectorXd>();
    d.encoder = std::move(s);
  }
  d.progress_bytes = r.value<std::uint64_t>();
  d.task_score = r.value<double>();
  d.container_score = r.value<double>();
  d.wall_s = r.value<double>();
  d.evaluation_s = r.value<double>();
  if (r.position() != body.size()) r.fail("trailing bytes");
  return d;
}

}  // namespace ruda
