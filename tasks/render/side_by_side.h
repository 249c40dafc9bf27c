// The same controllers on both engines, side by side: MuJoCo on the left, DART on the right, each
// half labelled and followed by its own camera, so a reader sees where the engines part.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tasks/render/elite_render.h"

namespace ruda {

// one video per item in folder (made if missing), NAME.mp4; settings.width is the whole frame's
// (each engine gets half; it must be a multiple of 4) and settings.engine is ignored. stored
// poses are not checked (each engine's result differs by design). progress(frames done, frames
// in all). throws RenderError / VideoError, and std::runtime_error when DART is missing or a
// replay is invalid on either engine
std::vector<std::string> render_side_by_side(const mjModel* m, const std::vector<RenderItem>& items,
                                             const RenderSettings& settings,
                                             const std::string& folder,
                                             const std::function<void(int, int)>& progress = {});

}  // namespace ruda
