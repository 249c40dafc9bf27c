// Numbers as the CSV tables, reports and captions write them: one definition for all.
#pragma once

#include <string>

namespace ruda {

// x with `significant` significant digits (printf's %g; the same as an ostream's default
// notation at that precision); "" for NaN, which CSV readers take as missing
std::string format_number(double x, int significant = 6);

// x with `decimals` digits after the point (printf's %f); "" for NaN
std::string format_fixed(double x, int decimals);

}  // namespace ruda
