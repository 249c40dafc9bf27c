// The MJCF model (--model PATH), through MuJoCo's loader with our error handlers and the
// hexapod checks an evaluator makes of it.
#include "engine/episode.h"
#include "engine/mujoco_model.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ruda::fuzz::expect_clean(data, size, [](const std::string& xml) {
    ruda::ModelPtr m = ruda::load_model_from_string(xml);
    ruda::make_episode_plan(m.get());
  });
  return 0;
}
