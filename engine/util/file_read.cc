#include "engine/util/file_read.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ruda {

std::optional<std::string> read_file_if_readable(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;  // opens, reads as nothing
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(bytes).str();
}

std::string read_file(const std::string& path, const std::string& what) {
  std::optional<std::string> bytes = read_file_if_readable(path);
  if (!bytes) throw std::runtime_error("cannot read " + (what.empty() ? "" : what + " ") + path);
  return std::move(*bytes);
}

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace ruda
