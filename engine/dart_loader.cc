// Loading the DART module (build/libruda_dart.so) on first use: see dart_backend.h for why it is
// a module of its own.
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "engine/dart_backend.h"

#ifndef RUDA_DART_MODULE
#define RUDA_DART_MODULE ""
#endif

namespace ruda {
namespace {

using MakeModel = DartModel* (*)(const mjModel*, const DartOptions*, std::string*, int*);

struct Module {
  MakeModel make = nullptr;
  std::string error;
};

// loaded once and never unloaded: simulators and models run the module's code
const Module& module() {
  static const Module loaded = [] {
    Module mod;
    const char* override_path = std::getenv("RUDA_DART_MODULE");
    const std::string path = override_path && *override_path ? override_path : RUDA_DART_MODULE;
    if (path.empty()) {
      mod.error =
          "the DART backend was not built (install libdart-dev, libdart-external-ikfast-dev, "
          "libdart-collision-ode-dev and libdart-collision-bullet-dev, then rebuild: "
          "tools/setup.sh does both)";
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
