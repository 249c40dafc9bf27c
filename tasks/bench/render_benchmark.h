// Rendering speed: frames/s of the offscreen renderer at given sizes, and the wall time of a
// whole clip (replay, render, encode), as ruda render makes it.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace ruda {

struct RenderSpeed {
  std::string quality;  // draft, standard or high
  int width = 0, height = 0;
  int frames = 0;           // timed
  double frames_per_s = 0;  // from the median frame time: draw, caption, read back, flip
};

struct RenderBenchmarkReport {
  std::vector<RenderSpeed> sizes;
  // one 3 s clip at 30 frames/s and 640 x 480, standard quality, through render_elites (median
  // of clip_runs)
  int clip_frames = 0;
  int clip_runs = 0;
  double clip_wall_s = 0;
  double clip_frames_per_s = 0;
};

// `ruda bench --render --json`'s objects (the sizes under "render")
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RenderSpeed, quality, width, height, frames, frames_per_s)
void to_json(nlohmann::json& j, const RenderBenchmarkReport& r);

// renders `frames` frames of a random controller's replay at each size and quality, then times
// the clip; progress gets 0..1
RenderBenchmarkReport run_render_benchmark(const mjModel* m,
                                           const std::vector<std::pair<int, int>>& sizes,
                                           const std::vector<std::string>& qualities, int frames,
                                           int clip_runs, std::uint64_t seed,
                                           const std::function<void(double)>& progress = {});

}  // namespace ruda
