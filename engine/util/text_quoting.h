// Text that leaves the program for another language, quoted for it in one place each (gnuplot's
// is tasks/analysis/gnuplot.h, JavaScript's tasks/explore/js_literal.h).
#pragma once

#include <string>

namespace ruda {

// a POSIX shell word that is the text itself, whatever it holds: as it is when it has only
// letters, digits and _@%+=:,./- (a plain path), else single-quoted with each ' written '\''
// ("it's" -> 'it'\''s'); for the commands ruda prints to copy and paste
std::string shell_quoted(const std::string& text);

// a CSV cell (RFC 4180): as it is, or double-quoted with each " doubled when it holds a comma, a
// quote or a line break
std::string csv_cell(const std::string& text);

// a file name in an #SBATCH --output or --error line, where Slurm expands %: each % doubled
std::string sbatch_filename(const std::string& path);

}  // namespace ruda
