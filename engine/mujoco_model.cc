#include "engine/mujoco_model.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

namespace ruda {
namespace {

[[noreturn]] void throw_mujoco_error(const char* msg) {
  throw MujocoError(std::string("MuJoCo: ") + msg);
}

// warnings are counted per mjData (d->warning); printing them from threads would garble logs
void ignore_mujoco_warning(const char*) {}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = ignore_mujoco_warning;
  });
}

ModelPtr load_model(const std::string& path) {
  install_mujoco_handlers();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw MujocoError("model file not found: " + path);
  }
  std::array<char, 1024> error{};
  mjModel* m = nullptr;
  try {
    if (path.size() > 4 && path.ends_with(".mjb")) {
      m = mj_loadModel(path.c_str(), nullptr);
    } else {
      m = mj_loadXML(path.c_str(), nullptr, error.data(), error.size());
    }
  } catch (const MujocoError& e) {
    throw MujocoError("cannot load model " + path + ": " + e.what());
  }
  if (!m) {
    std::string why = error[0] ? error.data() : "unreadable model";
    throw MujocoError("cannot load model " + path + ": " + why);
  }
  return ModelPtr(m);
}

ModelPtr load_model_from_string(const std::string& xml) {
  install_mujoco_handlers();
  // MuJoCo 2.2 has no in-memory XML loader: go through a private temporary file
  std::string tmpl = (std::filesystem::temp_directory_path() / "ruda-model-XXXXXX.xml").string();
  int fd = mkstemps(tmpl.data(), 4);
  if (fd < 0) throw MujocoError("cannot create a temporary model file");
  {
    std::ofstream out(tmpl);
    out << xml;
  }
  close(fd);
  try {
    ModelPtr m = load_model(tmpl);
    std::filesystem::remove(tmpl);
    return m;
  } catch (...) {
    std::filesystem::remove(tmpl);
    throw;
  }
}

DataPtr make_data(const mjModel* m) {
  mjData* d = nullptr;
  try {
    d = mj_makeData(m);
  } catch (const MujocoError& e) {
    throw MujocoError(std::string("cannot allocate mjData: ") + e.what());
  }
  if (!d) throw MujocoError("cannot allocate mjData");
  return DataPtr(d);
}

std::string default_model_path() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // an installed tree (bin/ruda, share/ruda/models/), then a build folder in the sources
    candidates.push_back(exe.parent_path().parent_path() / "share" / "ruda" / "models" /
                         "hexapod.xml");
    candidates.push_back(exe.parent_path().parent_path() / "models" / "hexapod.xml");
  }
  candidates.push_back(fs::current_path(ec) / "models" / "hexapod.xml");
  candidates.push_back(fs::path(RUDA_SOURCE_DIR) / "models" / "hexapod.xml");
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c.string();
  }
  return (fs::path("models") / "hexapod.xml").string();
}

std::string mujoco_version() {
  int v = mj_version();  // 222 for 2.2.2
  return std::to_string(v / 100) + "." + std::to_string((v / 10) % 10) + "." +
         std::to_string(v % 10);
}

}  // namespace ruda
