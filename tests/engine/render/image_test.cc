#include "engine/render/image.h"

#include <gtest/gtest.h>
#include <lodepng.h>

#include <cstdlib>
#include <cstring>

namespace ruda {
namespace {

RgbImage filled(int w, int h, unsigned char v) {
  RgbImage image(w, h);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = v + i % 7;
  return image;
}

TEST(ImageTest, PngRoundTripsThePixels) {
  const RgbImage image = filled(33, 17, 40);
  const std::string png = encode_png(image);
  unsigned char* out = nullptr;
  unsigned w = 0, h = 0;
  ASSERT_EQ(0u, lodepng_decode24(&out, &w, &h, reinterpret_cast<const unsigned char*>(png.data()),
                                 png.size()));
  EXPECT_EQ(w, 33u);
  EXPECT_EQ(h, 17u);
  EXPECT_EQ(0, std::memcmp(out, image.pixels.data(), image.pixels.size()));
  std::free(out);
}

TEST(ImageTest, GridLaysTilesOutRowByRow) {
  std::vector<RgbImage> tiles = {filled(10, 6, 0), filled(10, 6, 100), filled(10, 6, 200)};
  const RgbImage grid = tile_grid(tiles, 2, 4);
  EXPECT_EQ(grid.width, 2 * 10 + 3 * 4);
  EXPECT_EQ(grid.height, 2 * 6 + 3 * 4);
  // the third tile starts the second row
  const std::size_t at = (static_cast<std::size_t>(4 + 6 + 4) * grid.width + 4) * 3;
  EXPECT_EQ(grid.pixels[at], tiles[2].pixels[0]);
  // fewer tiles than columns: one row as wide as the tiles
  EXPECT_EQ(tile_grid({tiles[0]}, 4, 2).width, 10 + 2 * 2);
}

TEST(ImageTest, GridRejectsNoTilesOrMixedSizes) {
  EXPECT_THROW(tile_grid({}, 2, 1), std::invalid_argument);
  EXPECT_THROW(tile_grid({filled(4, 4, 0), filled(4, 6, 0)}, 2, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ruda
