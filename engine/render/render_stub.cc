// The render part in a build without OSMesa or lodepng (RUDA_RENDER=OFF, or AUTO and one is
// missing): making a renderer or a PNG fails with the option and packages that would build it.
#include <stdexcept>

#include "engine/render/image.h"
#include "engine/render/offscreen_renderer.h"

namespace ruda {
namespace {

constexpr const char* kRenderMissing =
    "this ruda was built without rendering (install libosmesa6-dev and liblodepng-dev and "
    "configure with -DRUDA_RENDER=ON)";

}  // namespace

bool render_available(std::string* why) {
  if (why) *why = kRenderMissing;
  return false;
}

std::string encode_png(const RgbImage&) { throw RenderError(kRenderMissing); }

struct OffscreenRenderer::Gl {};

OffscreenRenderer::OffscreenRenderer(const mjModel*, int, int, RenderQuality) {
  throw RenderError(kRenderMissing);
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::render(const double*, const mjvCamera&,
                               std::span<const std::array<double, 3>>, const Caption&, int, int,
                               unsigned char*) {
  throw RenderError(kRenderMissing);
}

}  // namespace ruda
