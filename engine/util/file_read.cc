#include "engine/util/file_read.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ruda {
namespace {

// reads path into *bytes under read_file's rules; returns "" or why it cannot
std::string read_bounded(const std::string& path, std::uintmax_t max_bytes, std::string* bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows a link
  if (ec || !fs::exists(status)) return "no such file";
  if (!fs::is_regular_file(status)) return "not a regular file";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "cannot tell its size";
  if (size > max_bytes) {
    return std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
           " such a file may have";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open it";
  // the size it had, no more: a file that grows while it is read is refused, not followed
  bytes->resize(size);
  in.read(bytes->data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) return "it shrank while read";
  if (in.peek() != std::char_traits<char>::eof()) return "it grew while read";
  return "";
}

}  // namespace

std::optional<std::string> read_file_if_readable(const std::string& path,
                                                 std::uintmax_t max_bytes) {
  std::string bytes;
  if (!read_bounded(path, max_bytes, &bytes).empty()) return std::nullopt;
  return bytes;
}

std::string read_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  std::string bytes;
  const std::string why = read_bounded(path, max_bytes, &bytes);
  if (!why.empty()) {
    throw std::runtime_error("cannot read " + (what.empty() ? "" : what + " ") + path +
                             (why == "no such file" || why == "cannot open it" ? "" : ": " + why));
  }
  return bytes;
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
