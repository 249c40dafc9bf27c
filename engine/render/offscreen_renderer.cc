#include "engine/render/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/mujoco_model.h"

namespace ruda {
namespace {

// geoms the scene keeps free for the trace, beyond the model's own
constexpr int kTraceGeoms = 2000;
constexpr double kTraceWidth = 3;       // pixels (GL line width)
constexpr double kTraceSpacing = 0.04;  // m between the path's points
constexpr double kTraceHeight = 0.002;  // m above the floor, so it is not z-fighting the plane
constexpr float kTraceColour[4] = {0.95f, 0.35f, 0.1f, 1.0f};

int font_scale_for(int height) {
  if (height >= 1000) return mjFONTSCALE_200;
  if (height >= 700) return mjFONTSCALE_150;
  return mjFONTSCALE_100;
}

}  // namespace

struct OffscreenRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;  // OSMesa's own framebuffer; MuJoCo draws offscreen
  ~Gl() {
    if (!context) return;
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // release before destroying
    OSMesaDestroyContext(context);
  }
};

bool render_available(std::string*) { return true; }

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height, RenderQuality quality)
    : m_(m), width_(width), height_(height), quality_(quality), gl_(std::make_unique<Gl>()) {
  if (width < 16 || height < 16 || width > kMaxRenderSize || height > kMaxRenderSize) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 16.." +
                                std::to_string(kMaxRenderSize) + " per side");
  }
  install_mujoco_handlers();
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);

  // a tiny window buffer: the picture goes to MuJoCo's offscreen framebuffer
  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->context) throw RenderError("OSMesa could not create a GL context");
  gl_->window.resize(64 * 64 * 4);
  if (!OSMesaMakeCurrent(gl_->context, gl_->window.data(), GL_UNSIGNED_BYTE, 64, 64)) {
    throw RenderError("OSMesa could not make its GL context current");
  }

  // MuJoCo sizes the offscreen buffer from the model: a copy carries the size asked for
  ModelPtr sized(mj_copyModel(nullptr, m));
  if (!sized) throw MujocoError("could not copy the model for rendering");
  sized->vis.global.offwidth = width;
  sized->vis.global.offheight = height;
  sized->vis.quality.offsamples = std::max(0, quality.samples);
  d_ = mj_makeData(m);
  if (!d_) throw MujocoError("could not allocate mjData for rendering");
  try {
    mjv_makeScene(m, &scene_, m->ngeom + kTraceGeoms);
    mjr_makeContext(sized.get(), &context_, font_scale_for(height));
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) {
      throw RenderError("MuJoCo's offscreen framebuffer is not available in this GL context");
    }
  } catch (...) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    mj_deleteData(d_);
    throw;
  }
  rows_.resize(static_cast<std::size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  mj_deleteData(d_);
}

void OffscreenRenderer::render(const double* qpos, const mjvCamera& camera,
                               std::span<const std::array<double, 3>> trace, const Caption& caption,
                               int width, int height, unsigned char* rgb) {
  if (width < 1 || height < 1 || width > width_ || height > height_) {
    throw std::invalid_argument("viewport larger than the renderer");
  }
  // the state's kinematics, then the scene MuJoCo sees from the camera
  mju_copy(d_->qpos, qpos, m_->nq);
  mju_zero(d_->qvel, m_->nv);
  mj_forward(m_, d_);
  mjvCamera cam = camera;
  mjv_updateScene(m_, d_, &option_, nullptr, &cam, mjCAT_ALL, &scene_);
  scene_.flags[mjRND_SHADOW] = quality_.shadows;
  scene_.flags[mjRND_REFLECTION] = quality_.reflection;

  // the path: line segments between points at least kTraceSpacing apart (every geom is a draw
  // call in each pass: a segment per frame would cost a third of the frame), ending at the last
  int kept = -1;
  for (int i = 0; i < static_cast<int>(trace.size()) && scene_.ngeom < scene_.maxgeom; ++i) {
    const bool last = i + 1 == static_cast<int>(trace.size());
    if (kept >= 0) {
      const auto& a = trace[kept];
      const auto& b = trace[i];
      const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
      if (length == 0 || (length < kTraceSpacing && !last)) continue;
      mjvGeom* g = scene_.geoms + scene_.ngeom++;
      mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, kTraceColour);
      mjv_makeConnector(g, mjGEOM_LINE, kTraceWidth, a[0], a[1], kTraceHeight, b[0], b[1],
                        kTraceHeight);
      g->category = mjCAT_DECOR;
    }
    kept = i;
  }

  // draw, caption, read back (GL's rows come bottom-up)
  const mjrRect viewport = {0, 0, width, height};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (!caption.titles.empty() || !caption.values.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, caption.titles.c_str(),
                caption.values.c_str(), &context_);
  }
  mjr_readPixels(rows_.data(), nullptr, viewport, &context_);
  if (const int error = mjr_getError()) {
    throw RenderError("OpenGL error " + std::to_string(error) + " while rendering");
  }
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::memcpy(rgb + y * row, rows_.data() + (height - 1 - y) * row, row);
  }
}

}  // namespace ruda
