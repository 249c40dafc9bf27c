// The genome: one individual's parameters, flat. Its one definition, below both the engine
// (where it is a controller's 308 weights, engine/controller.h: kGenomeSize, kGenomeLower,
// kGenomeUpper) and the QD code (which varies it without knowing what it encodes).
#pragma once

#include <vector>

namespace ruda {

using Genome = std::vector<double>;

}  // namespace ruda
