#include "engine/genome_file.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/controller.h"
#include "engine/json_text.h"
#include "engine/util/file_read.h"

namespace ruda {
namespace {

using nlohmann::json;

Genome to_genome(const json& j, const std::string& where) {
  if (!j.is_array()) throw std::runtime_error(where + ": a genome must be an array of numbers");
  Genome g;
  g.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) {
      throw std::runtime_error(where + ": value " + std::to_string(i) + " is not a number");
    }
    g.push_back(j[i].get<double>());
  }
  std::string why;
  if (!genome_is_valid(g, &why)) throw std::runtime_error(where + ": " + why);
  return g;
}

std::vector<Genome> to_genomes(const json& j, const std::string& where) {
  if (!j.is_array() || j.empty()) {
    throw std::runtime_error(where + ": expected a non-empty array of genomes");
  }
  std::vector<Genome> out;
  for (size_t i = 0; i < j.size(); ++i) {
    out.push_back(to_genome(j[i], where + ", genome " + std::to_string(i)));
  }
  return out;
}

}  // namespace

std::vector<Genome> parse_genomes(const std::string& text, const std::string& source) {
  json j;
  try {
    j = parse_json_unique_keys(text);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
  if (j.is_array()) {
    if (!j.empty() && j[0].is_array()) return to_genomes(j, source);
    return {to_genome(j, source)};
  }
  if (!j.is_object()) throw std::runtime_error(source + ": expected a JSON array or object");
  for (const auto& [key, value] : j.items()) {
    if (key != "genome" && key != "genomes") {
      throw std::runtime_error(source + ": unknown key '" + key +
                               "' (expected 'genome' or 'genomes')");
    }
  }
  if (j.contains("genome") == j.contains("genomes")) {
    throw std::runtime_error(source + ": expected exactly one of 'genome' or 'genomes'");
  }
  if (j.contains("genome")) return {to_genome(j["genome"], source + ", 'genome'")};
  return to_genomes(j["genomes"], source + ", 'genomes'");
}

std::vector<Genome> read_genome_file(const std::string& path) {
  return parse_genomes(read_file(path, "genome file", kMaxTextFileBytes), path);
}

}  // namespace ruda
