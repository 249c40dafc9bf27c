// Genome files (ruda eval --genome, ruda render --genome, ruda compare --genomes).
#include <cmath>

#include "engine/genome_file.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ruda::fuzz::expect_clean(data, size, [](const std::string& text) {
    for (const ruda::Genome& g : ruda::parse_genomes(text, "fuzz.json")) {
      if (g.size() != 308) std::abort();  // the reader promises 308 numbers within bounds
      for (double x : g) {
        if (!std::isfinite(x) || x < -1 || x > 1) std::abort();
      }
    }
  });
  return 0;
}
