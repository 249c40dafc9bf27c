// Variation and selection: polynomial mutation, uniform selection with replacement.
#pragma once

#include <vector>

#include "qd/rng.h"
#include "qd/types.h"

namespace ruda {

struct MutationConfig {
  double eta = 10;      // distribution index eta_m
  double rate = 0.3;    // probability that a gene mutates
  double lower = -1.0;  // genome bounds
  double upper = 1.0;
};

// polynomial mutation of every gene with probability rate:
//   r ~ U(0,1); delta = (2r)^(1/(eta+1)) - 1 if r < 0.5 else 1 - (2(1-r))^(1/(eta+1));
//   gene += delta (upper - lower), clipped to the bounds
void polynomial_mutation(Genome& genome, const MutationConfig& config, Rng& rng);

// `count` slots drawn uniformly with replacement from [0, size); size > 0
std::vector<std::size_t> select_uniform(std::size_t size, std::size_t count, Rng& rng);

// a genome of `length` genes, each uniform in the bounds, drawn from the loop's generator (the
// initial population; engine/random_genomes.h's random_genome is a seeded batch's genome,
// independent of any run)
Genome uniform_genome(std::size_t length, const MutationConfig& config, Rng& rng);

}  // namespace ruda
