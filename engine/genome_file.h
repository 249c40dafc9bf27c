// Reading genomes from JSON files.
#pragma once

#include <string>
#include <vector>

#include "engine/evaluation.h"

namespace ruda {

// reads one or more genomes from a JSON file holding one of:
//   [g0, g1, ...]                   one genome
//   [[...], [...]]                  several genomes
//   {"genome": [...]}               one genome
//   {"genomes": [[...], ...]}       several genomes
// each genome must have 308 finite numbers. throws std::runtime_error naming the file and the
// first problem (missing file, malformed JSON, unknown key, wrong type or length, NaN)
std::vector<Genome> read_genome_file(const std::string& path);

// the same, from JSON text; `source` names it in error messages
std::vector<Genome> parse_genomes(const std::string& text, const std::string& source);

}  // namespace ruda
