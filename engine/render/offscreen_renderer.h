// Headless rendering of the robot with OSMesa (software OpenGL: no display, no GPU).
//
// One renderer owns one GL context, made current on the thread that builds it: that thread is
// the render thread, and every later call must come from it. MuJoCo draws into its offscreen
// buffer (mjFB_OFFSCREEN), sized here rather than by <visual><global offwidth offheight>.
// The process must not link libEGL: MuJoCo 2.2's GL loader looks for EGL before OSMesa.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ruda {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// text drawn in the top-left corner: a column of titles and a column of values, one line each
struct Caption {
  std::string titles;
  std::string values;
};

// what a frame costs in software GL: shadows take a pass from the light, the floor's reflection a
// mirrored pass, and multisampling draws every pixel `samples` times (ruda bench --render)
struct RenderQuality {
  bool shadows = true;
  bool reflection = false;
  int samples = 0;  // multisample anti-aliasing, 0 for none
};

// "draft" (no shadows), "standard" (shadows) or "high" (shadows, reflection, 4x anti-aliasing);
// throws std::invalid_argument for anything else
RenderQuality parse_render_quality(const std::string& name);

// whether this build renders; otherwise *why names the packages and the CMake option (so a
// command can refuse before its other work, as dart_backend_available lets it for DART)
bool render_available(std::string* why = nullptr);

// the largest image a renderer may be built for, per side
inline constexpr int kMaxRenderSize = 4096;

class OffscreenRenderer {
 public:
  // m must outlive the renderer; throws RenderError (no context) or MujocoError (MuJoCo's GL
  // set-up failed) and std::invalid_argument for a size outside [16, kMaxRenderSize]
  OffscreenRenderer(const mjModel* m, int width, int height, RenderQuality quality = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // draws the robot in state qpos (nq values) seen by camera, a path on the floor through the
  // points of `trace` (world x y z; z ignored) and the caption, in a width x height viewport
  // (at most the renderer's size); writes width x height x 3 bytes of RGB to rgb, rows top to
  // bottom
  void render(const double* qpos, const mjvCamera& camera,
              std::span<const std::array<double, 3>> trace, const Caption& caption, int width,
              int height, unsigned char* rgb);

 private:
  struct Gl;  // the OSMesa context, kept out of this header
  const mjModel* m_;
  int width_, height_;
  RenderQuality quality_;
  std::unique_ptr<Gl> gl_;
  mjData* d_ = nullptr;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rows_;  // the viewport as GL returns it, bottom row first
};

}  // namespace ruda
