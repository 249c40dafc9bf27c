#include "engine/util/build_info.h"

namespace ruda {

const BuildInfo& build_info() {
  static const BuildInfo info = {RUDA_VERSION,           RUDA_BUILD_ARCH,     RUDA_BUILD_FLAGS,
                                 RUDA_BUILD_TYPE,        RUDA_COMPILER,       RUDA_BUILT_MPI != 0,
                                 RUDA_BUILT_RENDER != 0, RUDA_BUILT_DART != 0};
  return info;
}

std::string build_summary() {
  const BuildInfo& b = build_info();
  std::string parts;
  for (auto [built, name] : {std::pair{b.mpi, "mpi"}, {b.render, "render"}, {b.dart, "dart"}}) {
    if (built) parts += std::string(parts.empty() ? "" : " ") + name;
  }
  return "ruda " + b.version + " (" + b.arch + ", " + b.compiler + ", " + b.build_type +
         "; parts: " + (parts.empty() ? "none" : parts) + ")\nflags: " + b.flags +
         "\nservo step: MuJoCo's friction-loss rows aimed at each servo's command, the solver "
         "started at the commands; solver options from the model (a run's summary.json records "
         "them)";
}

}  // namespace ruda
