#include <stdexcept>

#include "engine/render/offscreen_renderer.h"

namespace ruda {

RenderQuality parse_render_quality(const std::string& name) {
  if (name == "draft") return {false, false, 0};
  if (name == "standard") return {true, false, 0};
  if (name == "high") return {true, true, 4};
  throw std::invalid_argument("unknown render quality '" + name + "' (draft, standard or high)");
}

}  // namespace ruda
