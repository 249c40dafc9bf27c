#include "tasks/bench/render_benchmark.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "engine/bench/throughput.h"
#include "engine/random_genomes.h"
#include "engine/render/follow_camera.h"
#include "engine/render/offscreen_renderer.h"
#include "engine/replay.h"
#include "engine/util/elapsed.h"
#include "engine/util/quantiles.h"
#include "tasks/render/elite_render.h"

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

RenderBenchmarkReport run_render_benchmark(const mjModel* m,
                                           const std::vector<std::pair<int, int>>& sizes,
                                           const std::vector<std::string>& qualities, int frames,
                                           int clip_runs, std::uint64_t seed,
                                           const std::function<void(double)>& progress) {
  RenderBenchmarkReport report;
  const double steps =
      static_cast<double>(sizes.size() * qualities.size() * frames + clip_runs * 90);
  double done = 0;
  auto advance = [&](double n) {
    done += n;
    if (progress) progress(done / steps);
  };

  // frames along a replay, drawn as ruda render draws them
  const EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  const Genome genome = random_genome(seed, 0);
  const Replay replay = replay_genome(m, plan, d.get(), genome, kEpisodeSeconds);
  const int root = plan.layout.root_qpos;
  for (const auto& quality : qualities) {
    for (const auto& [w, h] : sizes) {
      OffscreenRenderer renderer(m, w, h, parse_render_quality(quality));
      std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
      std::vector<double> times;
      FollowCamera camera;
      std::vector<std::array<double, 3>> trace;
      const Caption caption{"elite\ntime", "0\n0.00 s"};
      for (int f = -3; f < frames; ++f) {  // three warm-up frames
        const double* q = replay.state(replay.state_at(std::max(f, 0) / 30.0));
        camera.follow(q + root, 1 / 30.0);
        trace.push_back({q[root], q[root + 1], q[root + 2]});
        const auto t0 = Clock::now();
        renderer.render(q, camera.camera(), trace, caption, w, h, rgb.data());
        if (f >= 0) {
          times.push_back(seconds_since(t0));
          advance(1);
        }
      }
      report.sizes.push_back({quality, w, h, frames, 1.0 / median(times)});
    }
  }

  // the whole clip, into a folder removed afterwards
  const auto folder =
      std::filesystem::temp_directory_path() / ("ruda-render-bench-" + std::to_string(getpid()));
  RenderSettings settings;  // 640 x 480, 30 frames/s, 3 s
  RenderItem item;
  item.genome = genome;
  item.name = "clip";
  item.label = "clip";
  item.lines = {{"genome", "random"}};
  std::vector<double> walls;
  try {
    const RenderOutputs planned =
        plan_render_outputs(folder.string(), {item}, false, /*overwrite=*/true);
    for (int r = 0; r < clip_runs; ++r) {
      const auto t0 = Clock::now();
      const RenderOutputs out = render_elites(m, {item}, settings, planned);
      walls.push_back(seconds_since(t0));
      report.clip_frames = out.frames;
      advance(90);
    }
  } catch (...) {
    std::filesystem::remove_all(folder);
    throw;
  }
  std::filesystem::remove_all(folder);
  report.clip_runs = clip_runs;
  report.clip_wall_s = median(walls);
  report.clip_frames_per_s = report.clip_frames / report.clip_wall_s;
  return report;
}

void to_json(nlohmann::json& j, const RenderBenchmarkReport& r) {
  j = {{"render", r.sizes},
       {"clip_frames", r.clip_frames},
       {"clip_runs", r.clip_runs},
       {"clip_wall_s", r.clip_wall_s},
       {"clip_frames_per_s", r.clip_frames_per_s}};
}
}  // namespace ruda
