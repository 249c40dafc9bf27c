// What the suites share: whole-file reads, fresh temporary folders, the message an error
// carries.
#pragma once

#include <unistd.h>

#include <exception>
#include <filesystem>
#include <string>

#include "engine/util/file_read.h"

namespace ruda::testing {

// the file's bytes ("" when it cannot be read: the tests compare contents)
inline std::string read_all(const std::filesystem::path& p) {
  return read_file_if_readable(p.string()).value_or("");
}

// a fresh, empty folder under the temporary directory, unique to this process
inline std::filesystem::path fresh_folder(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p =
      fs::temp_directory_path() / ("ruda-test-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// the message of the Error that f throws, "" when it throws none (another exception escapes)
template <typename Error = std::exception, typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace ruda::testing
