// Numbers as the CSV tables and reports write them.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace ruda {

// x with `digits` significant digits (printf's %g); empty for NaN, which CSV readers take as
// missing
inline std::string table_number(double x, int digits = 6) {
  if (std::isnan(x)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

}  // namespace ruda
