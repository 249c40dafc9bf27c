// The archive's .npy files (ruda render, analyze, compare --run read them back).
#include "tasks/run/npy.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ruda::fuzz::expect_clean(data, size, [](const std::string& bytes) {
    const ruda::NpyArray a = ruda::parse_npy(bytes, "fuzz.npy");
    // what was accepted is self-consistent: the shape's product is the number of values read
    std::size_t n = 1;
    for (std::size_t d : a.shape) n *= d;
    if (n != a.values.size()) std::abort();
  });
  return 0;
}
