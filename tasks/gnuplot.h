// Drawing figures with gnuplot (Debian gnuplot-nox, run as a process): a script whose outputs
// appear under their names only when gnuplot succeeds.
#pragma once

#include <string>
#include <vector>

namespace ruda {

// runs `script` with gnuplot; every path of `outputs` must be written by the script as
// PATH.partial (output_for gives that name) and is renamed to PATH on success. throws
// std::runtime_error with gnuplot's last message (or that it is missing), leaving no partial
// file behind. the script is kept next to the outputs as script_path only while it runs
void run_gnuplot(const std::string& script, const std::string& script_path,
                 const std::vector<std::string>& outputs);

// the name a script writes `path` to: "set output '<output_for(path)>'"
std::string output_for(const std::string& path);

// text as a gnuplot string (double-quoted; line breaks kept)
std::string gnuplot_quoted(const std::string& text);

}  // namespace ruda
