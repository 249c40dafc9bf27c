// The JSON run configuration (--config FILE, a run folder's config.json).
#include "tasks/run/run_config.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ruda::fuzz::expect_clean(data, size, [](const std::string& text) {
    ruda::RunConfig config;
    ruda::parse_config_text(text, "fuzz.json", config);
    config.validate();
    // a configuration that passed is one a run can be built from and written back
    ruda::RunConfig again;
    again.apply_json(config.to_json(), "written back");
  });
  return 0;
}
