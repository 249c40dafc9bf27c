#include "engine/random_genomes.h"

#include <random>

#include "engine/controller.h"

namespace ruda {

std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

Genome random_genome(std::uint64_t seed, std::uint64_t index) {
  // mt19937_64's output sequence is fixed by the standard; the distributions are not
  std::mt19937_64 gen(mix_seed(mix_seed(seed) ^ index));
  Genome g(kGenomeSize);
  for (double& v : g) v = kGenomeLower + unit_double(gen()) * (kGenomeUpper - kGenomeLower);
  return g;
}

std::vector<Genome> random_genomes(std::uint64_t seed, std::size_t count) {
  std::vector<Genome> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(random_genome(seed, i));
  return out;
}

}  // namespace ruda
