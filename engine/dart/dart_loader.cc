// Loading the DART module (build/libruda_dart.so) on first use: see dart_backend.h for why it is
// a module of its own.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "engine/dart/dart_backend.h"

namespace ruda {
namespace {

using MakeModel = DartModel* (*)(const mjModel*, const DartOptions*, std::string*, int*);

constexpr const char* kModuleName = "libruda_dart.so";

// where the module is looked for: $RUDA_DART_MODULE when set; else beside the binary (the build
// tree: build/ruda, build/libruda_dart.so) or in ../lib/ruda/ from it (an installed tree)
std::vector<std::string> module_candidates() {
  const char* override_path = std::getenv("RUDA_DART_MODULE");
  if (override_path && *override_path) return {override_path};
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return {};
  return {(exe_dir / kModuleName).string(),
          (exe_dir.parent_path() / "lib" / "ruda" / kModuleName).string()};
}

struct Module {
  MakeModel make = nullptr;
  std::string error;
};

// loaded once and never unloaded: simulators and models run the module's code
const Module& module() {
  static const Module loaded = [] {
    Module mod;
    std::string path, tried;
    for (const std::string& candidate : module_candidates()) {
      tried += (tried.empty() ? "" : ", ") + candidate;
      if (std::filesystem::exists(candidate)) {
        path = candidate;
        break;
      }
    }
    if (path.empty()) {
      mod.error = "the DART backend " + std::string(kModuleName) + " was not found (looked for " +
                  tried + "; set RUDA_DART_MODULE to its path)";
      return mod;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      mod.error = std::string("cannot load the DART backend: ") + dlerror();
      return mod;
    }
    mod.make = reinterpret_cast<MakeModel>(dlsym(handle, "ruda_dart_make_model"));
    if (!mod.make) mod.error = "the DART backend " + path + " has no entry point";
    return mod;
  }();
  return loaded;
}

}  // namespace

bool dart_backend_available(std::string* why) {
  const Module& mod = module();
  if (why) *why = mod.error;
  return mod.make != nullptr;
}

std::shared_ptr<const DartModel> make_dart_model(const mjModel* m, const DartOptions& options) {
  const Module& mod = module();
  if (!mod.make) throw std::runtime_error(mod.error);
  std::string error;
  int kind = 0;
  DartModel* model = mod.make(m, &options, &error, &kind);
  if (!model) {
    if (kind == 1) throw std::invalid_argument(error);
    throw std::runtime_error("DART: " + error);
  }
  return std::shared_ptr<const DartModel>(model);
}

}  // namespace ruda
