// An enum's names written once: a table of (value, name) pairs that both the name of a value
// and the value of a name are read from (a config's "variant", a task on the command line).
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ruda {

template <typename E, std::size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

// v's name in names; "unknown" for a value the table lacks
template <typename E, std::size_t N>
const char* enum_name(const EnumNames<E, N>& names, E v) {
  for (const auto& [value, name] : names)
    if (value == v) return name;
  return "unknown";
}

// every name, in the table's order (a command line's choices, a default list)
template <typename E, std::size_t N>
std::vector<std::string> enum_name_list(const EnumNames<E, N>& names) {
  std::vector<std::string> out;
  for (const auto& [value, name] : names) out.emplace_back(name);
  return out;
}

// the value named `name`; throws std::invalid_argument "unknown WHAT 'NAME' (a, b or c)"
template <typename E, std::size_t N>
E parse_enum(const EnumNames<E, N>& names, const std::string& name, const char* what) {
  for (const auto& [value, n] : names)
    if (name == n) return value;
  std::string known;
  for (std::size_t i = 0; i < N; ++i) {
    if (i) known += i + 1 == N ? " or " : ", ";
    known += names[i].second;
  }
  throw std::invalid_argument(std::string("unknown ") + what + " '" + name + "' (" + known + ")");
}

}  // namespace ruda
