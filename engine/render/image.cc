#include "engine/render/image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace ruda {

RgbImage tile_grid(const std::vector<RgbImage>& tiles, int columns, int gap) {
  if (tiles.empty()) throw std::invalid_argument("no tiles to lay out");
  if (columns < 1) throw std::invalid_argument("a grid needs at least one column");
  const int w = tiles[0].width, h = tiles[0].height;
  const int n = static_cast<int>(tiles.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  RgbImage grid(cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap);
  std::memset(grid.pixels.data(), 24, grid.pixels.size());
  for (int i = 0; i < n; ++i) {
    const RgbImage& t = tiles[i];
    if (t.width != w || t.height != h) throw std::invalid_argument("tiles of different sizes");
    const int x0 = gap + (i % cols) * (w + gap), y0 = gap + (i / cols) * (h + gap);
    for (int y = 0; y < h; ++y) {
      std::memcpy(&grid.pixels[(static_cast<std::size_t>(y0 + y) * grid.width + x0) * 3],
                  &t.pixels[static_cast<std::size_t>(y) * w * 3], static_cast<std::size_t>(w) * 3);
    }
  }
  return grid;
}

}  // namespace ruda
