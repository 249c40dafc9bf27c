#include "qd/variation.h"

#include <algorithm>
#include <cmath>

namespace ruda {

void polynomial_mutation(Genome& genome, const MutationConfig& c, Rng& rng) {
  const double exponent = 1.0 / (c.eta + 1.0);
  for (double& gene : genome) {
    // both draws happen for every gene, so the stream of numbers does not depend on outcomes
    const double mutate = rng.uniform();
    const double r = rng.uniform();
    if (mutate >= c.rate) continue;
    const double delta =
        r < 0.5 ? std::pow(2 * r, exponent) - 1 : 1 - std::pow(2 * (1 - r), exponent);
    gene = std::clamp(gene + delta * (c.upper - c.lower), c.lower, c.upper);
  }
}

std::vector<std::size_t> select_uniform(std::size_t size, std::size_t count, Rng& rng) {
  std::vector<std::size_t> out(count);
  for (auto& s : out) s = rng.below(size);
  return out;
}

Genome uniform_genome(std::size_t length, const MutationConfig& c, Rng& rng) {
  Genome g(length);
  for (double& v : g) v = rng.uniform(c.lower, c.upper);
  return g;
}

}  // namespace ruda
