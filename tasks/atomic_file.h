// Writing files so that a reader never sees a half-written one.
#pragma once

#include <string>

namespace ruda {

// writes text to a temporary file next to path, flushes it to disk, then renames it over path.
// throws std::runtime_error naming path when any step fails; path is then left as it was
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace ruda
