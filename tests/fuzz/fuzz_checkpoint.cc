// Checkpoints (ruda run --resume). The input is the checkpoint's body: the checksum is
// appended here, so that the fuzzer reaches the decoder behind it (a damaged checksum is
// refused first, tested in tasks/experiment_test.cc).
#include <cstring>

#include "engine/util/binary_io.h"
#include "tasks/run/checkpoint.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ruda::fuzz::expect_clean(data, size, [](std::string bytes) {
    const std::uint64_t sum = ruda::fnv1a(bytes.data(), bytes.size());
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    ruda::decode_checkpoint(bytes, "checkpoint.bin");
  });
  return 0;
}
