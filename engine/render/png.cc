// PNG encoding with lodepng: the render part's (render_stub.cc stands in without it).
#include <lodepng.h>

#include <cstdlib>
#include <stdexcept>

#include "engine/render/image.h"

namespace ruda {

std::string encode_png(const RgbImage& image) {
  unsigned char* out = nullptr;
  std::size_t size = 0;
  const unsigned error =
      lodepng_encode24(&out, &size, image.pixels.data(), image.width, image.height);
  std::string bytes;
  if (!error) bytes.assign(reinterpret_cast<const char*>(out), size);
  std::free(out);
  if (error) throw std::runtime_error(std::string("PNG encoding: ") + lodepng_error_text(error));
  return bytes;
}

}  // namespace ruda
