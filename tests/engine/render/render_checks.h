// Pixel checks shared by the rendering tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "engine/render/image.h"

namespace ruda::testing {

// pixels of the torso's blue (rgba 0.2 0.45 0.75): blue well above red; the floor is grey
inline int torso_pixels(const RgbImage& image) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    n += image.pixels[i + 2] > image.pixels[i] + 50;
  }
  return n;
}

// the largest minus the smallest brightness: a blank or uniform frame has none
inline int colour_spread(const RgbImage& image) {
  int lo = 255 * 3, hi = 0;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    const int v = image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return (hi - lo) / 3;
}

// mean absolute difference per channel, for images of one size
inline double mean_difference(const RgbImage& a, const RgbImage& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  }
  return a.pixels.empty() ? 0 : sum / a.pixels.size();
}

}  // namespace ruda::testing
