// Reading a whole file, with an error that names it.
#pragma once

#include <optional>
#include <string>

namespace ruda {

// the file's bytes; throws std::runtime_error "cannot read [WHAT ]PATH" when it cannot be opened
// or read (what: "config file", "genome file", ...; empty for a plain "cannot read PATH")
std::string read_file(const std::string& path, const std::string& what = "");

// the file's bytes, or nothing when it cannot be read
std::optional<std::string> read_file_if_readable(const std::string& path);

// the last non-empty line of a text file (a child's log), "" when none or unreadable
std::string last_line_of(const std::string& path);

}  // namespace ruda
