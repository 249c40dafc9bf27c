// Reading a whole file, with an error that names it, and never without bounds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ruda {

// the most any whole-file read takes unless its kind says less (the caps of each kind below;
// RELIABILITY.md "Hostile inputs")
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{4}
                                                << 30;  // 4 GiB: .npy, checkpoints
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{256}
                                                    << 20;  // configs, genomes, claims

// the file's bytes. path must name a regular file (a link is followed, then checked: a device,
// a FIFO or /dev/zero is refused before any read) of at most max_bytes; throws
// std::runtime_error "cannot read [WHAT ]PATH[: why]" otherwise (what: "config file", ...)
std::string read_file(const std::string& path, const std::string& what = "",
                      std::uintmax_t max_bytes = kMaxFileBytes);

// the file's bytes, or nothing when it cannot be read under the same rules
std::optional<std::string> read_file_if_readable(const std::string& path,
                                                 std::uintmax_t max_bytes = kMaxFileBytes);

// the last non-empty line of a text file (a child's log), "" when none or unreadable
std::string last_line_of(const std::string& path);

}  // namespace ruda
