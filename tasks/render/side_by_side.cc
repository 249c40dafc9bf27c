#include "tasks/render/side_by_side.h"

#include <filesystem>
#include <stdexcept>

#include "engine/render/follow_camera.h"
#include "engine/render/image.h"
#include "engine/render/offscreen_renderer.h"
#include "engine/render/video_writer.h"
#include "engine/util/number_format.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// copies a half-width image into the left or right half of frame
void paste_half(const RgbImage& half, bool right, RgbImage& frame) {
  const std::size_t row = static_cast<std::size_t>(half.width) * 3;
  for (int y = 0; y < half.height; ++y) {
    std::copy_n(half.pixels.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                frame.pixels.begin() +
                    static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * frame.width * 3 +
                                                (right ? row : 0)));
  }
}

}  // namespace

std::vector<std::string> render_side_by_side(const mjModel* m, const std::vector<RenderItem>& in,
                                             const RenderSettings& settings,
                                             const std::string& folder,
                                             const std::function<void(int, int)>& progress) {
  RenderSettings s = settings;
  s.validate();
  if (s.width % 4 != 0) {
    throw std::invalid_argument("side-by-side width must be a multiple of 4 (got " +
                                std::to_string(s.width) + ")");
  }
  if (in.empty()) throw std::invalid_argument("nothing selected to render");
  std::vector<RenderItem> items = in;
  for (auto& item : items) item.stored_final_pose.reset();
  s.engine = "mujoco";
  const std::vector<Replay> mujoco = replay_render_items(m, items, s);
  s.engine = "dart";
  const std::vector<Replay> dart = replay_render_items(m, items, s);

  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot write to " + folder + ": " +
                             (error ? error.message() : "not a folder"));
  }
  const int half_w = s.width / 2;
  OffscreenRenderer renderer(m, half_w, s.height, s.quality);
  const int root = make_episode_plan(m).layout.root_qpos;
  const int frames = s.frames();
  const double dt = 1.0 / s.fps;
  RgbImage frame(s.width, s.height), half(half_w, s.height);
  std::vector<std::string> videos;
  int done = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string path = (fs::path(folder) / (items[i].name + ".mp4")).string();
    VideoWriter video(path, s.width, s.height, s.fps);
    struct Side {
      const Replay* replay;
      const char* engine;
      FollowCamera camera;
      std::vector<std::array<double, 3>> trace;
    };
    Side sides[2] = {{&mujoco[i], "MuJoCo", {}, {}}, {&dart[i], "DART", {}, {}}};
    for (int f = 0; f < frames; ++f) {
      for (int k = 0; k < 2; ++k) {
        Side& side = sides[k];
        const double* q = side.replay->state(side.replay->state_at(f * dt));
        side.camera.follow(q + root, dt);
        if (s.trace) side.trace.push_back({q[root], q[root + 1], q[root + 2]});
        const Caption caption{
            std::string(side.engine) + "   " + items[i].label,
            format_fixed(f * dt, 2) + " s   x " + format_fixed(q[root], 2) + " m"};
        renderer.render(q, side.camera.camera(), side.trace, caption, half_w, s.height,
                        half.pixels.data());
        paste_half(half, k == 1, frame);
      }
      video.write_frame(frame.pixels.data());
      if (progress) progress(++done, frames * static_cast<int>(items.size()));
    }
    video.finish();
    videos.push_back(path);
  }
  return videos;
}

}  // namespace ruda
