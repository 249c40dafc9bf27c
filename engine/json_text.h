// Reading JSON that people write (configs, genome files, claims): nlohmann's parser, with keys
// checked to be unique in every object.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ruda {

// text as JSON, refusing an object that names a key twice (nlohmann's parser keeps the last
// silently: a config with batch_size 8 and then 1000000 would run the larger). throws
// std::invalid_argument, "malformed JSON (...)" or "key 'K' appears twice in one object"
nlohmann::json parse_json_unique_keys(const std::string& text);
// the same, each error prefixed with `source` (the file it came from): "SOURCE: malformed JSON ..."
nlohmann::json parse_json_unique_keys(const std::string& text, const std::string& source);

}  // namespace ruda
