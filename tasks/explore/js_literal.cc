#include "tasks/explore/js_literal.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace ruda {

std::string js_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

std::string js_string(const std::string& text) {
  // "</script" inside a string would end an inline script; the data lives in its own file, but
  // escaping the slash costs nothing
  std::string s =
      nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '/') {
      out += "\\/";
    } else if (s.compare(i, 3, "\xe2\x80\xa8") == 0 || s.compare(i, 3, "\xe2\x80\xa9") == 0) {
      // U+2028 and U+2029 end a line in JavaScript before ES2019, even inside a string
      out += s[i + 2] == '\xa8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string js_numbers(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    out += js_number(values[i]);
  }
  return out + "]";
}

std::string js_strings(const std::vector<std::string>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    out += js_string(values[i]);
  }
  return out + "]";
}

}  // namespace ruda
