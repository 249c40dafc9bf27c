// RGB images in memory: PNG encoding (lodepng) and the grid a poster is made of.
#pragma once

#include <string>
#include <vector>

namespace ruda {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;  // (height x width x 3), top row first

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3) {}
};

// the PNG file's bytes; throws std::runtime_error when encoding fails
std::string encode_png(const RgbImage& image);

// tiles of one size laid out row by row, `columns` per row, `gap` pixels apart and around, on a
// dark background; throws std::invalid_argument for no tiles or tiles of different sizes
RgbImage tile_grid(const std::vector<RgbImage>& tiles, int columns, int gap);

}  // namespace ruda
