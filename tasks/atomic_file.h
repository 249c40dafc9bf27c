// Writing files so that a reader never sees a half-written one.
#pragma once

#include <string>

namespace ruda {

// writes text to a temporary file next to path, flushes it to disk, then renames it over path.
// throws std::runtime_error naming path when any step fails; path is then left as it was
void write_file_atomically(const std::string& path, const std::string& text);

// whether a file name is one of write_file_atomically's temporaries (NAME.tmp-XXXXXX): what a
// process killed while writing leaves behind, never a file anyone reads
bool is_atomic_temporary(const std::string& filename);

// removes the temporaries left in dir (not below it); returns how many
int remove_atomic_temporaries(const std::string& dir);

}  // namespace ruda
