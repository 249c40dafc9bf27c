// Drawing figures with gnuplot (Debian gnuplot-nox, run as a process): a script whose outputs
// appear under their names only when gnuplot succeeds.
#pragma once

#include <string>
#include <vector>

namespace ruda {

// runs `script` with gnuplot; every path of `outputs` must be written by the script under the
// temporary name output_for gives and is renamed to PATH on success. throws std::runtime_error
// with gnuplot's last message (or that it is missing), leaving no temporary behind. the script
// and gnuplot's log are kept as temporaries of script_path only while it runs
void run_gnuplot(const std::string& script, const std::string& script_path,
                 const std::vector<std::string>& outputs);

// the name a script writes `path` to: "set output '<output_for(path)>'"
std::string output_for(const std::string& path);

// text as a gnuplot string expression that is data, never code: single-quoted (gnuplot runs
// backquoted commands inside double quotes, never inside single ones; a ' is written ''), and
// each control character (a line break, say) a double-quoted octal escape joined on with '.':
// 'first line'."\012".'second'. The one place ruda quotes for gnuplot
std::string gnuplot_quoted(const std::string& text);

}  // namespace ruda
