#include "engine/json_text.h"

#include <set>
#include <stdexcept>
#include <vector>

namespace ruda {

nlohmann::json parse_json_unique_keys(const std::string& text) {
  using nlohmann::json;
  // the keys seen so far in each object being parsed, innermost last
  std::vector<std::set<std::string>> open;
  std::string repeated;
  auto check = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      open.emplace_back();
    } else if (event == json::parse_event_t::object_end) {
      if (!open.empty()) open.pop_back();
    } else if (event == json::parse_event_t::key && !open.empty() && repeated.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!open.back().insert(key).second) repeated = key;
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, check);
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("malformed JSON (") + e.what() + ")");
  }
  if (!repeated.empty()) {
    throw std::invalid_argument("key '" + repeated + "' appears twice in one object");
  }
  return j;
}

nlohmann::json parse_json_unique_keys(const std::string& text, const std::string& source) {
  try {
    return parse_json_unique_keys(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

}  // namespace ruda
