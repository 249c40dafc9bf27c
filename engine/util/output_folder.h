// Where a command may write: the output folders that commands fill with many files (analyze's,
// explore's and compare's --out) and the single output files (eval's --out), checked before any
// work so that a bad --out costs nothing and nothing a user already has is replaced.
#pragma once

#include <string>

namespace ruda {

// checks that folder may be filled (the caller creates it): an absent folder may; an existing
// one when it is empty, or with overwrite (the command's --force) when it holds files; never
// when it, or anything below it, is a symbolic link: a write through one lands where the user
// did not point. throws std::runtime_error naming the folder and the way out
void check_output_folder(const std::string& folder, bool overwrite);

// checks that path can be created as a new file: it does not exist yet, and a file can be made
// beside it (a temporary is created there and removed, so /proc or a read-only mount fails here
// and not after the work). throws std::runtime_error naming path
void check_new_output_file(const std::string& path);

}  // namespace ruda
