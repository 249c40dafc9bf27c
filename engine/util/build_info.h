// What this binary is: its version, the instruction set and flags it was compiled with, and
// which optional parts it has. Results are reproducible bit for bit within one build; another
// -march or compiler may round differently (docs/builds.md).
#pragma once

#include <string>

namespace ruda {

struct BuildInfo {
  std::string version;  // ruda's
  std::string arch;     // -march (x86-64-v3 unless configured otherwise)
  std::string flags;    // the compiler's flags for this build type, -march and FP contraction
  std::string build_type;
  std::string compiler;                            // e.g. "GNU 12.2.0"
  bool mpi = false, render = false, dart = false;  // the optional parts built (CMake RUDA_*)
};

const BuildInfo& build_info();

// "ruda 0.1.0 (x86-64-v3, GNU 12.2.0, Release; parts: mpi render dart)" and a line of flags
std::string build_summary();

}  // namespace ruda
