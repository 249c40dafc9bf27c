#include "tasks/run/archive_folder.h"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <sstream>
#include <tuple>

#include "engine/util/atomic_file.h"
#include "tasks/hexapod/hexapod_scorer.h"
#include "tasks/run/npy.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// one (n x width) float64 array from a per-elite extractor
template <typename F>
std::vector<double> rows_of(const Archive& a, std::size_t width, F&& f) {
  std::vector<double> out;
  out.reserve(a.size() * width);
  for (const auto& e : a.elites()) {
    auto row = f(e);
    if (row.size() != width) throw std::runtime_error("archive field of inconsistent width");
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

std::vector<double> slice(const std::vector<double>& v, int begin, int n) {
  return {v.begin() + begin, v.begin() + begin + n};
}

std::string number(double x) {
  if (std::isnan(x)) return "";
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// per elite: 1 when it is in the relevance buffer
std::vector<std::uint8_t> buffer_membership(const Archive& a, const RelevanceBuffer* buffer) {
  std::set<std::int64_t> in_buffer;
  if (buffer) {
    for (const auto& m : buffer->members()) in_buffer.insert(m.id);
  }
  std::vector<std::uint8_t> member;
  for (const auto& e : a.elites()) member.push_back(in_buffer.count(e.id) ? 1 : 0);
  return member;
}

// the archive's .npy files in folder; returns index.json, which describes them
nlohmann::json write_archive_arrays(const fs::path& folder, const Archive& a,
                                    const RelevanceBuffer* buffer,
                                    const std::vector<double>& descriptors, std::size_t d,
                                    const std::vector<std::uint8_t>& member) {
  const std::size_t n = a.size();
  const std::size_t g = n ? a.elite(0).genome.size() : 0;
  const std::size_t o = n ? a.elite(0).observation.size() : 0;
  std::vector<double> features =
      rows_of(a, kFeatureCount, [](const Individual& e) { return e.features; });
  auto feature = [&](int begin, int width) {
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) {
      auto row = slice(features, static_cast<int>(i * kFeatureCount) + begin, width);
      out.insert(out.end(), row.begin(), row.end());
    }
    return out;
  };
  std::vector<double> fitness;
  std::vector<std::int64_t> ids;
  for (const auto& e : a.elites()) {
    fitness.push_back(e.fitness);
    ids.push_back(e.id);
  }

  nlohmann::json index = {{"elites", n}, {"files", nlohmann::json::object()}};
  auto put = [&](const std::string& name, const std::string& bytes,
                 const std::vector<std::size_t>& shape, const std::string& dtype,
                 const std::string& what) {
    write_file_atomically((folder / (name + ".npy")).string(), bytes);
    index["files"][name] = {
        {"file", name + ".npy"}, {"shape", shape}, {"dtype", dtype}, {"description", what}};
  };
  put("genomes", npy_bytes(rows_of(a, g, [](const Individual& e) { return e.genome; }), {n, g}),
      {n, g}, "float64", "controller parameters (engine/controller.h layout)");
  put("descriptors", npy_bytes(descriptors, {n, d}), {n, d}, "float64", "descriptor of each elite");
  put("fitness", npy_bytes(fitness, {n}), {n}, "float64", "QD fitness (NaN: the variant has none)");
  put("final_pose", npy_bytes(feature(kFeatureFinalPose, 6), {n, 6}), {n, 6}, "float64",
      "final torso x y z and the paper's roll pitch yaw (pitch +pi/2 upright, -pi/2 on its back), "
      "world frame");
  put("final_pose_initial", npy_bytes(feature(kFeatureFinalPoseInitial, 6), {n, 6}), {n, 6},
      "float64",
      "final torso pose in the initial frame (roll pitch yaw: X-Y-Z Euler angles of the rotation)");
  put("up_z", npy_bytes(feature(kFeatureUpZ, 1), {n}), {n}, "float64",
      "z of the torso's final up axis: +1 upright, -1 on its back");
  put("duty_factor", npy_bytes(feature(kFeatureDutyFactor, 6), {n, 6}), {n, 6}, "float64",
      "fraction of steps each leg's tibia touches the floor (engine/contact_rule.h)");
  put("body_orientation", npy_bytes(feature(kFeatureBodyOrientation, 6), {n, 6}), {n, 6}, "float64",
      "fractions of time roll, pitch, yaw are above +0.005 pi / below -0.005 pi");
  put("servo_extremes", npy_bytes(feature(kFeatureServoExtremes, 2), {n, 2}), {n, 2}, "float64",
      "largest joint speed (rad/s) and actuator force (N m) over the episode");
  put("observations",
      npy_bytes(rows_of(a, o, [](const Individual& e) { return e.observation; }), {n, o}), {n, o},
      "float64", "sensory streams, (18 x 30) stream-major per row");
  put("ids", npy_bytes(ids, {n}), {n}, "int64", "creation order of each elite");
  put("in_buffer", npy_bytes(member, {n}), {n}, "uint8",
      "1 when the elite is in the relevance buffer");
  if (buffer && !buffer->empty()) {
    const auto& bd = buffer->descriptors();
    const std::size_t bn = bd.rows(), bdim = bd.cols();
    put("buffer_descriptors",
        npy_bytes(std::vector<double>(bd.data(), bd.data() + bn * bdim), {bn, bdim}), {bn, bdim},
        "float64", "descriptors of the relevance buffer's members");
  }
  return index;
}

// archive.csv: the scalar columns, for pandas
std::string archive_csv(const Archive& a, const std::vector<double>& descriptors, std::size_t d,
                        const std::vector<std::uint8_t>& member) {
  const std::size_t n = a.size();
  std::string csv =
      "id,fitness,in_buffer,x,y,z,roll,pitch,yaw,up_z,x_initial,y_initial,yaw_initial";
  // appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
  auto cell = [&csv](const std::string& text) {
    csv += ',';
    csv += text;
  };
  for (int l = 0; l < 6; ++l) cell("duty_factor_" + std::to_string(l));
  for (const char* o6 : {"roll_above", "roll_below", "pitch_above", "pitch_below", "yaw_above",
                         "yaw_below", "max_joint_speed", "max_joint_torque"})
    cell(o6);
  for (std::size_t k = 0; k < d; ++k) cell("descriptor_" + std::to_string(k));
  csv += '\n';
  for (std::size_t i = 0; i < n; ++i) {
    const auto& e = a.elite(i);
    const auto& f = e.features;
    csv += std::to_string(e.id);
    cell(number(e.fitness));
    cell(std::to_string(member[i]));
    for (int k : {0, 1, 2, 3, 4, 5}) cell(number(f[kFeatureFinalPose + k]));
    cell(number(f[kFeatureUpZ]));
    for (int k : {6, 7, 11}) cell(number(f[kFeatureFinalPose + k]));
    for (int k = 0; k < 14; ++k) cell(number(f[kFeatureDutyFactor + k]));
    for (std::size_t k = 0; k < d; ++k) cell(number(descriptors[i * d + k]));
    csv += '\n';
  }
  return csv;
}

}  // namespace

void write_archive_folder(const std::string& dir, const Archive& a, const RelevanceBuffer* buffer) {
  const fs::path folder = fs::path(dir) / "archive";
  fs::create_directories(folder);
  const std::size_t n = a.size();
  const std::size_t d = n ? static_cast<std::size_t>(a.dimension()) : 0;
  const std::vector<std::uint8_t> member = buffer_membership(a, buffer);
  const std::vector<double> descriptors(a.descriptors().data(), a.descriptors().data() + n * d);
  const nlohmann::json index = write_archive_arrays(folder, a, buffer, descriptors, d, member);
  write_file_atomically((folder / "archive.csv").string(), archive_csv(a, descriptors, d, member));
  write_file_atomically((folder / "index.json").string(), index.dump(2) + "\n");
}

namespace {

// the archive's arrays as written, each checked to hold a row per elite of its width
struct ArchiveArrays {
  NpyArray genomes, descriptors, fitness, pose, pose_initial, duty, orientation, extremes,
      observations, ids, in_buffer, up_z;
};

ArchiveArrays read_archive_arrays(const fs::path& folder) {
  auto load = [&](const std::string& name) {
    return read_npy((folder / (name + ".npy")).string());
  };
  ArchiveArrays a{load("genomes"),
                  load("descriptors"),
                  load("fitness"),
                  load("final_pose"),
                  load("final_pose_initial"),
                  load("duty_factor"),
                  load("body_orientation"),
                  load("servo_extremes"),
                  load("observations"),
                  load("ids"),
                  load("in_buffer"),
                  {}};
  if (!fs::exists(folder / "up_z.npy")) {
    throw std::runtime_error((folder / "up_z.npy").string() +
                             " is missing: the run predates robot revision 2 (CHANGELOG.md)");
  }
  a.up_z = load("up_z");
  const std::size_t n = a.genomes.rows();
  using Field = std::tuple<const char*, const NpyArray*, std::size_t>;  // width 0: any
  for (const auto& [name, array, width] :
       std::initializer_list<Field>{{"descriptors", &a.descriptors, 0},
                                    {"fitness", &a.fitness, 1},
                                    {"final_pose", &a.pose, 6},
                                    {"final_pose_initial", &a.pose_initial, 6},
                                    {"duty_factor", &a.duty, 6},
                                    {"body_orientation", &a.orientation, 6},
                                    {"servo_extremes", &a.extremes, 2},
                                    {"up_z", &a.up_z, 1},
                                    {"observations", &a.observations, 0},
                                    {"ids", &a.ids, 1},
                                    {"in_buffer", &a.in_buffer, 1}}) {
    if (array->rows() != n || (width && array->row_width() != width)) {
      throw std::runtime_error((folder / name).string() + ".npy does not match genomes.npy (" +
                               std::to_string(n) + " rows)");
    }
  }
  return a;
}

// elite i of the arrays, its features where the archive keeps them
Individual archive_elite(const ArchiveArrays& a, std::size_t i) {
  auto row = [i](const NpyArray& array) {
    const std::size_t w = array.row_width();
    return std::vector<double>(array.values.begin() + i * w, array.values.begin() + (i + 1) * w);
  };
  Individual e;
  e.genome = row(a.genomes);
  e.observation = row(a.observations);
  e.features.resize(kFeatureCount);
  std::copy_n(a.pose.values.begin() + i * 6, 6, e.features.begin() + kFeatureFinalPose);
  std::copy_n(a.pose_initial.values.begin() + i * 6, 6,
              e.features.begin() + kFeatureFinalPoseInitial);
  std::copy_n(a.duty.values.begin() + i * 6, 6, e.features.begin() + kFeatureDutyFactor);
  std::copy_n(a.orientation.values.begin() + i * 6, 6,
              e.features.begin() + kFeatureBodyOrientation);
  std::copy_n(a.extremes.values.begin() + i * 2, 2, e.features.begin() + kFeatureServoExtremes);
  e.features[kFeatureUpZ] = a.up_z.values[i];
  e.fitness = a.fitness.values[i];
  e.id = static_cast<std::int64_t>(a.ids.values[i]);
  return e;
}

}  // namespace

ArchiveRecords read_archive_folder(const std::string& dir) {
  const fs::path folder = fs::path(dir) / "archive";
  if (!fs::exists(folder / "index.json")) {
    throw std::runtime_error(dir + " has no archive (archive/index.json is missing: the run has " +
                             "not finished, or this is not a run folder)");
  }
  const ArchiveArrays a = read_archive_arrays(folder);
  const std::size_t n = a.genomes.rows(), d = a.descriptors.row_width();
  ArchiveRecords r;
  r.descriptors.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (std::size_t i = 0; i < n; ++i) {
    r.elites.push_back(archive_elite(a, i));
    for (std::size_t k = 0; k < d; ++k) r.descriptors(i, k) = a.descriptors.values[i * d + k];
    r.in_buffer.push_back(a.in_buffer.values[i] != 0);
  }
  if (fs::exists(folder / "buffer_descriptors.npy")) {
    const NpyArray b = read_npy((folder / "buffer_descriptors.npy").string());
    if (b.rows() > 0 && b.row_width() != d) {
      throw std::runtime_error((folder / "buffer_descriptors").string() +
                               ".npy does not match descriptors.npy (" + std::to_string(d) +
                               " columns)");
    }
    r.buffer_descriptors.resize(static_cast<Eigen::Index>(b.rows()), static_cast<Eigen::Index>(d));
    for (std::size_t i = 0; i < b.rows(); ++i) {
      for (std::size_t k = 0; k < d; ++k) r.buffer_descriptors(i, k) = b.values[i * d + k];
    }
  }
  return r;
}

}  // namespace ruda
