// Random genomes drawn from (seed, index), so a batch is the same whatever thread makes it.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/evaluation.h"

namespace ruda {

// splitmix64: a well-mixed 64-bit hash, used to derive independent seeds
std::uint64_t mix_seed(std::uint64_t x);

// a uniform double in [0, 1) from 64 random bits (53 of them), identical on every platform
inline double unit_double(std::uint64_t bits) { return (bits >> 11) * 0x1.0p-53; }

// genome `index` of the random batch `seed`: every gene uniform within the genome bounds
Genome random_genome(std::uint64_t seed, std::uint64_t index);

// genomes 0..count-1 of the random batch `seed`
std::vector<Genome> random_genomes(std::uint64_t seed, std::size_t count);

}  // namespace ruda
