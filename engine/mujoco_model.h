// Loading MuJoCo models, RAII handles, and the process-wide error handlers.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace ruda {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// an error raised by MuJoCo (mju_error) or found while loading a model
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// replaces MuJoCo's default handlers (print, wait for Enter, exit) with ones that throw
// MujocoError (errors) and stay quiet (warnings: they are counted in mjData::warning).
// process-global; idempotent; call before starting threads (load_model does)
void install_mujoco_handlers();

// loads and compiles an MJCF (or MJB) file; throws MujocoError naming the file and the problem
ModelPtr load_model(const std::string& path);

// compiles an MJCF document held in memory (tests); throws MujocoError
ModelPtr load_model_from_string(const std::string& xml);

// allocates an mjData for m; throws MujocoError on failure
DataPtr make_data(const mjModel* m);

// the default model path, the first that exists of: share/ruda/models/hexapod.xml of an
// installed tree (bin/ruda), models/hexapod.xml beside the executable's folder (build/ruda in
// the sources), in the working directory, or in the source tree the binary was built from
std::string default_model_path();

// MuJoCo's version as "2.2.2"
std::string mujoco_version();

}  // namespace ruda
