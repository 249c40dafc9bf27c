// Seconds of wall time since a moment: what every timing and timeout in ruda measures.
#pragma once

#include <chrono>

namespace ruda {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ruda
