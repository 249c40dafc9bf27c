#include "engine/mujoco_model.h"
#include "tools/commands.h"

namespace ruda {

void add_model_option(CLI::App* sub, std::string& path) {
  path = default_model_path();
  sub->add_option("--model", path, "MJCF model of the hexapod")->capture_default_str();
}

void add_threads_option(CLI::App* sub, int& threads) {
  threads = 0;
  sub->add_option("--threads", threads, "simulation threads (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

}  // namespace ruda
