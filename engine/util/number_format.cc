#include "engine/util/number_format.h"

#include <cmath>
#include <cstdio>

namespace ruda {

std::string format_number(double x, int significant) {
  if (std::isnan(x)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", significant, x);
  return b;
}

std::string format_fixed(double x, int decimals) {
  if (std::isnan(x)) return "";
  char b[512];  // %f of 1e308 has 309 digits before the point
  std::snprintf(b, sizeof b, "%.*f", decimals, x);
  return b;
}

}  // namespace ruda
