#include "engine/controller.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace ruda {

ControllerOutputs controller_forward(std::span<const double> g, const ControllerInputs& in) {
  constexpr int kB1 = kControllerInputs * kControllerHidden;
  constexpr int kW2 = kB1 + kControllerHidden;
  constexpr int kB2 = kW2 + kControllerHidden * kControllerOutputs;

  // hidden layer
  std::array<double, kControllerHidden> hidden;
  for (int h = 0; h < kControllerHidden; ++h) {
    const double* w = g.data() + h * kControllerInputs;
    double sum = g[kB1 + h];
    for (int i = 0; i < kControllerInputs; ++i) sum += w[i] * in[i];
    hidden[h] = std::tanh(sum);
  }

  // output layer
  ControllerOutputs out;
  for (int o = 0; o < kControllerOutputs; ++o) {
    const double* w = g.data() + kW2 + o * kControllerHidden;
    double sum = g[kB2 + o];
    for (int h = 0; h < kControllerHidden; ++h) sum += w[h] * hidden[h];
    out[o] = std::tanh(sum);
  }
  return out;
}

bool genome_is_valid(std::span<const double> genome, std::string* why) {
  if (genome.size() != static_cast<size_t>(kGenomeSize)) {
    if (why) {
      *why = "genome has " + std::to_string(genome.size()) + " values, expected " +
             std::to_string(kGenomeSize);
    }
    return false;
  }
  for (size_t i = 0; i < genome.size(); ++i) {
    if (!std::isfinite(genome[i])) {
      if (why) *why = "genome value " + std::to_string(i) + " is not finite";
      return false;
    }
    // the search space: variation never leaves it, so a value outside is a damaged or foreign
    // genome, not a controller of this robot
    if (genome[i] < kGenomeLower || genome[i] > kGenomeUpper) {
      if (why) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", genome[i]);
        *why = "genome value " + std::to_string(i) + " is " + value + ", outside the bounds [" +
               std::to_string(static_cast<int>(kGenomeLower)) + ", " +
               std::to_string(static_cast<int>(kGenomeUpper)) + "]";
      }
      return false;
    }
  }
  return true;
}

}  // namespace ruda
