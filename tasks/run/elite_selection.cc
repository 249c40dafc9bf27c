#include "tasks/run/elite_selection.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "qd/rng.h"
#include "tasks/hexapod/downstream_task.h"

namespace ruda {
namespace {

// a count or row written in decimal digits only
std::size_t parse_number(const std::string& text, const std::string& spec) {
  if (text.empty() || text.size() > 12 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("--select " + spec + ": '" + text + "' is not a whole number");
  }
  return std::stoull(text);
}

const char* kForms = "best, top:K, index:I,J,..., buffer or random:K";

}  // namespace

EliteSelection parse_elite_selection(const std::string& spec) {
  EliteSelection s;
  const auto colon = spec.find(':');
  const std::string head = spec.substr(0, colon);
  const std::string tail = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const bool has_tail = colon != std::string::npos;
  if ((head == "best" || head == "buffer") && !has_tail) {
    s.kind = head == "best" ? EliteSelection::Kind::kTop : EliteSelection::Kind::kBuffer;
    return s;
  }
  if ((head == "top" || head == "random") && has_tail) {
    s.kind = head == "top" ? EliteSelection::Kind::kTop : EliteSelection::Kind::kRandom;
    s.count = parse_number(tail, spec);
    if (s.count == 0) throw std::invalid_argument("--select " + spec + ": selects nothing");
    return s;
  }
  if (head == "index" && has_tail) {
    s.kind = EliteSelection::Kind::kIndex;
    std::stringstream items(tail);
    std::string item;
    while (std::getline(items, item, ',')) s.rows.push_back(parse_number(item, spec));
    if (s.rows.empty() || tail.back() == ',') {
      throw std::invalid_argument("--select " + spec + ": list the rows, e.g. index:0,4,9");
    }
    return s;
  }
  throw std::invalid_argument("--select '" + spec + "' is not one of " + kForms);
}

std::vector<std::size_t> select_elites(const EliteSelection& s, const ArchiveRecords& archive,
                                       TaskKind task, std::uint64_t seed) {
  const std::size_t n = archive.elites.size();
  if (n == 0) throw std::invalid_argument("the archive is empty: nothing to select");
  std::vector<std::size_t> rows;
  switch (s.kind) {
    case EliteSelection::Kind::kIndex:
      for (std::size_t r : s.rows) {
        if (r >= n) {
          throw std::invalid_argument("--select index " + std::to_string(r) +
                                      " is out of range: the archive holds " + std::to_string(n) +
                                      " elites (rows 0.." + std::to_string(n - 1) + ")");
        }
      }
      return s.rows;
    case EliteSelection::Kind::kRandom: {
      // a partial Fisher-Yates shuffle: distinct rows, reproducible from the seed
      std::vector<std::size_t> all(n);
      std::iota(all.begin(), all.end(), 0);
      Rng rng(seed);
      const std::size_t k = std::min(s.count, n);
      for (std::size_t i = 0; i < k; ++i) std::swap(all[i], all[i + rng.below(n - i)]);
      return {all.begin(), all.begin() + k};
    }
    case EliteSelection::Kind::kTop:
    case EliteSelection::Kind::kBuffer:
      for (std::size_t r = 0; r < n; ++r) {
        if (s.kind == EliteSelection::Kind::kTop || archive.in_buffer[r]) rows.push_back(r);
      }
      if (rows.empty()) {
        throw std::invalid_argument(
            "--select buffer: this run has no relevance buffer (only ruda and rmes keep one)");
      }
      break;
  }
  std::vector<double> score(n);
  for (std::size_t r : rows) score[r] = elite_task_score(task, archive.elites[r]);
  std::stable_sort(rows.begin(), rows.end(),
                   [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
  if (s.kind == EliteSelection::Kind::kTop) rows.resize(std::min(s.count, rows.size()));
  return rows;
}

}  // namespace ruda
