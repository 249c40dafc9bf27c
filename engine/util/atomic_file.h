// Writing files so that a reader never sees a half-written one.
#pragma once

#include <string>

namespace ruda {

// writes text to a temporary file next to path, flushes it to disk, then renames it over path.
// throws std::runtime_error naming path when any step fails; path is then left as it was
void write_file_atomically(const std::string& path, const std::string& text);

// reserves a temporary beside path (an empty file, PATH.tmp-XXXXXX, made with mkstemp) for
// output another program writes (ffmpeg's video, gnuplot's figure, a child's log): the caller
// renames it over path when it is complete, or removes it. throws std::runtime_error naming path
std::string reserve_temporary_for(const std::string& path);

// the temporary name this process gives path when a script must name it before it exists
// (gnuplot's "set output"): PATH.tmp- and this process's id in six base-36 digits
std::string process_temporary_for(const std::string& path);

// whether a file name is one of the temporaries above (NAME.tmp-XXXXXX): what a
// process killed while writing leaves behind, never a file anyone reads
bool is_atomic_temporary(const std::string& filename);

// removes the temporaries left in dir (and below it when recursive); returns how many
int remove_atomic_temporaries(const std::string& dir, bool recursive = false);

}  // namespace ruda
