#include "tasks/render/elite_render.h"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "engine/dart/dart_backend.h"
#include "engine/episode.h"
#include "engine/render/follow_camera.h"
#include "engine/render/image.h"
#include "engine/render/offscreen_renderer.h"
#include "engine/render/video_writer.h"
#include "engine/replay.h"
#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/run/run_config.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

constexpr int kPosterColumns = 4;
constexpr int kPosterGap = 4;            // pixels between and around the poster's tiles
constexpr int kFullCaptionHeight = 400;  // frames at least this tall get the full caption

std::string pose_text(const Pose& p) {
  return "x " + format_fixed(p.x, 2) + "  y " + format_fixed(p.y, 2) + "  z " +
         format_fixed(p.z, 2) + "  roll " + format_fixed(p.roll, 2) + "  pitch " +
         format_fixed(p.pitch, 2) + "  yaw " + format_fixed(p.yaw, 2) + "  up_z " +
         format_fixed(p.up_z, 2);
}

// a descriptor's first coordinates; the rest elided
std::string descriptor_text(const RowMatrix& descriptors, std::size_t row) {
  constexpr Eigen::Index kShown = 6;
  std::string text = "(";
  for (Eigen::Index k = 0; k < descriptors.cols() && k < kShown; ++k) {
    if (k) text += ", ";
    text += format_fixed(descriptors(static_cast<Eigen::Index>(row), k), 2);
  }
  if (descriptors.cols() > kShown) text += ", ...";
  return text + ")";
}

bool same_pose(const Pose& a, const Pose& b) { return std::memcmp(&a, &b, sizeof(Pose)) == 0; }

std::string joined(const std::vector<std::pair<std::string, std::string>>& lines, bool titles) {
  std::string text;
  for (const auto& [title, value] : lines) {
    if (!text.empty()) text += '\n';
    text += titles ? title : value;
  }
  return text;
}

using Trace = std::vector<std::array<double, 3>>;

// one item's frames into video, the camera following the torso, trace collecting its path
// (when drawn) and on_frame called after each
template <typename OnFrame>
void render_clip(OffscreenRenderer& renderer, const RenderItem& item, const Replay& replay,
                 const RenderSettings& s, int root, FollowCamera& camera, Trace& trace,
                 RgbImage& frame, VideoWriter& video, OnFrame&& on_frame) {
  const int frames = s.frames();
  const double dt = 1.0 / s.fps;
  // small frames get the short label: the full caption would cover the robot
  const bool compact = s.height < kFullCaptionHeight;
  Caption caption{compact ? item.label : joined(item.lines, true) + "\ntime", ""};
  const std::string values = compact ? "" : joined(item.lines, false) + "\n";
  for (int f = 0; f < frames; ++f) {
    const double* q = replay.state(replay.state_at(f * dt));
    camera.follow(q + root, dt);
    if (s.trace) trace.push_back({q[root], q[root + 1], q[root + 2]});
    if (compact) {
      caption.values = format_fixed(f * dt, 2) + " s";
    } else {
      caption.values = values + format_fixed(f * dt, 2) + " s";
    }
    renderer.render(q, camera.camera(), trace, caption, s.width, s.height, frame.pixels.data());
    video.write_frame(frame.pixels.data());
    on_frame();
  }
}

// the poster's tile of an item: the final state, with the whole path
RgbImage poster_tile(OffscreenRenderer& renderer, const RenderItem& item, const Replay& replay,
                     const RenderSettings& s, int root, const FollowCamera& camera, Trace& trace) {
  const int tile_w = std::max(16, (s.width / 2) & ~1), tile_h = std::max(16, (s.height / 2) & ~1);
  const double* last = replay.state(replay.state_at(s.seconds));
  if (s.trace) trace.push_back({last[root], last[root + 1], last[root + 2]});
  RgbImage tile(tile_w, tile_h);
  renderer.render(last, camera.camera(), trace, Caption{item.label, ""}, tile_w, tile_h,
                  tile.pixels.data());
  return tile;
}

}  // namespace

std::vector<Replay> replay_render_items(const mjModel* m, const std::vector<RenderItem>& items,
                                        const RenderSettings& s) {
  const int n = static_cast<int>(items.size());
  const int threads = std::max(1, std::min(n, s.threads > 0 ? s.threads : omp_get_max_threads()));
  const EpisodePlan plan = make_episode_plan(m);
  std::vector<Replay> replays(n);
  if (s.engine == "dart") {
    // DART's set-up is not thread-safe: every simulator is built before the parallel section
    const auto model = make_dart_model(m, s.dart);
    std::vector<std::unique_ptr<EpisodeSimulator>> sims;
    for (int t = 0; t < threads; ++t) sims.push_back(model->make_simulator());
#pragma omp parallel for num_threads(threads) schedule(dynamic)
    for (int i = 0; i < n; ++i) {
      replays[i] = replay_genome(*sims[omp_get_thread_num()], plan, items[i].genome, s.seconds);
    }
  } else {
    std::vector<DataPtr> data;
    for (int t = 0; t < threads; ++t) data.push_back(make_data(m));
#pragma omp parallel for num_threads(threads) schedule(dynamic)
    for (int i = 0; i < n; ++i) {
      replays[i] =
          replay_genome(m, plan, data[omp_get_thread_num()].get(), items[i].genome, s.seconds);
    }
  }
  for (int i = 0; i < n; ++i) {
    const EvaluationResult& r = replays[i].result;
    if (!r.valid())
      throw std::runtime_error(items[i].name + ": the replay is invalid: " + r.reason);
    if (items[i].stored_final_pose && !same_pose(r.final_pose, *items[i].stored_final_pose)) {
      throw std::runtime_error(items[i].name + ": the replay on " + s.engine +
                               " does not reproduce the stored result (final pose " +
                               pose_text(r.final_pose) + " vs stored " +
                               pose_text(*items[i].stored_final_pose) +
                               "): was the model, the engine or the build changed since the run?");
    }
  }
  return replays;
}

void RenderSettings::validate() const {
  auto size_ok = [](int s) { return s >= 16 && s <= kMaxRenderSize && s % 2 == 0; };
  if (!size_ok(width) || !size_ok(height)) {
    throw std::invalid_argument("--width and --height must be even and within 16.." +
                                std::to_string(kMaxRenderSize) + " (got " + std::to_string(width) +
                                "x" + std::to_string(height) + ")");
  }
  if (fps < 1 || fps > 120) {
    throw std::invalid_argument("--fps must be within 1..120 (got " + std::to_string(fps) + ")");
  }
  if (!(seconds > 0 && seconds <= 60)) {
    throw std::invalid_argument("--seconds must be within (0, 60] (got " +
                                format_fixed(seconds, 3) + ")");
  }
  if (threads < 0) throw std::invalid_argument("--threads must not be negative");
  check_engine_name(engine);
}

int RenderSettings::frames() const {
  return std::max(1, static_cast<int>(std::lround(fps * seconds)));
}

namespace {

// the plan's files must be new unless overwrite, and never links
void refuse_clobbering(const RenderOutputs& plan, bool overwrite) {
  std::vector<std::string> files = plan.videos;
  files.push_back(plan.poster);
  for (const auto& f : files) {
    if (fs::is_symlink(f)) {
      throw std::runtime_error(f + " is a symbolic link: ruda does not write through one");
    }
    if (!overwrite && fs::exists(f)) {
      throw std::runtime_error(f + " already exists: remove it, choose another --out, or give " +
                               "--force");
    }
  }
}

}  // namespace

RenderOutputs plan_render_outputs(const std::string& out, const std::vector<RenderItem>& items,
                                  bool montage, bool overwrite) {
  if (items.empty()) throw std::invalid_argument("nothing selected to render");
  RenderOutputs plan;
  const fs::path path(out);
  fs::path folder = path.extension() == ".mp4" ? path.parent_path() : path;
  if (folder.empty()) folder = ".";
  if (fs::is_symlink(folder)) {
    throw std::runtime_error(folder.string() + " is a symbolic link: ruda does not write through " +
                             "one");
  }
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot write to " + folder.string() + ": " +
                             (error ? error.message() : "not a folder"));
  }
  if (path.extension() == ".mp4") {
    if (!montage && items.size() > 1) {
      throw std::invalid_argument("--out " + out + " names one video but " +
                                  std::to_string(items.size()) +
                                  " behaviours are selected: add --montage or give a folder");
    }
    plan.videos = {out};
    plan.poster = fs::path(out).replace_extension(".png").string();
    refuse_clobbering(plan, overwrite);
    return plan;
  }
  if (montage) {
    plan.videos = {(folder / "montage.mp4").string()};
  } else {
    for (const auto& item : items) plan.videos.push_back((folder / (item.name + ".mp4")).string());
  }
  plan.poster = (folder / "poster.png").string();
  refuse_clobbering(plan, overwrite);
  return plan;
}

std::vector<RenderItem> render_items_from_run(const std::string& dir,
                                              const EliteSelection& selection, std::uint64_t seed,
                                              RunConfig* run_config) {
  const RunFolder folder(dir);
  folder.require_run();
  RunConfig config;
  read_run_config_file(folder.config().string(), config);
  const TaskKind task = config.task_kind();
  const ArchiveRecords archive = read_archive_folder(dir);
  if (config.model.empty()) config.model = default_model_path();
  if (run_config) *run_config = config;

  const std::string run = fs::path(dir).lexically_normal().filename().empty()
                              ? fs::path(dir).lexically_normal().parent_path().filename().string()
                              : fs::path(dir).lexically_normal().filename().string();
  std::vector<RenderItem> items;
  for (std::size_t row : select_elites(selection, archive, task, seed)) {
    const Individual& e = archive.elites[row];
    const auto& f = e.features;
    const Pose stored{f[kFeatureFinalPose + 0],
                      f[kFeatureFinalPose + 1],
                      f[kFeatureFinalPose + 2],
                      f[kFeatureFinalPose + 3],
                      f[kFeatureFinalPose + 4],
                      f[kFeatureFinalPose + 5],
                      f[kFeatureUpZ]};
    const double score = elite_task_score(task, e);
    RenderItem item;
    item.genome = e.genome;
    item.name = "elite-" + std::to_string(row);
    item.label =
        "elite " + std::to_string(row) + "   " + task_name(task) + " " + format_fixed(score, 2);
    item.lines = {{"run", run + "  (" + config.variant + (config.on_dart() ? ", DART" : "") + ")"},
                  {"elite", std::to_string(row) + "  (id " + std::to_string(e.id) + ")"},
                  {std::string(task_name(task)) + " score", format_fixed(score, 3)},
                  {"fitness", std::isnan(e.fitness) ? "none" : format_fixed(e.fitness, 3)},
                  {"descriptor", descriptor_text(archive.descriptors, row)},
                  {"final pose", pose_text(stored)}};
    if (archive.in_buffer[row]) item.lines.push_back({"buffer", "relevant"});
    item.stored_final_pose = stored;
    items.push_back(std::move(item));
  }
  return items;
}

std::vector<RenderItem> render_items_from_genomes(const std::string& path,
                                                  const std::vector<Genome>& genomes) {
  const std::string stem = fs::path(path).stem().string();
  std::vector<RenderItem> items;
  for (std::size_t k = 0; k < genomes.size(); ++k) {
    RenderItem item;
    item.genome = genomes[k];
    item.name = genomes.size() == 1 ? stem : stem + "-" + std::to_string(k);
    item.label = genomes.size() == 1 ? stem : stem + " " + std::to_string(k);
    item.lines = {{"genome", fs::path(path).filename().string() +
                                 (genomes.size() == 1 ? "" : "  #" + std::to_string(k))}};
    items.push_back(std::move(item));
  }
  return items;
}

RenderOutputs render_elites(const mjModel* m, const std::vector<RenderItem>& items,
                            const RenderSettings& s, const RenderOutputs& planned,
                            const std::function<void(int, int)>& progress) {
  s.validate();
  const int n = static_cast<int>(items.size());
  if (n == 0) throw std::invalid_argument("nothing selected to render");
  if (planned.videos.size() != (s.montage ? 1u : items.size()) || planned.poster.empty()) {
    throw std::invalid_argument("the planned outputs do not match the items (plan_render_outputs)");
  }
  const EpisodePlan plan = make_episode_plan(m);
  const std::vector<Replay> replays = replay_render_items(m, items, s);

  // render on this thread, one GL context; ffmpeg encodes alongside in its own process
  OffscreenRenderer renderer(m, s.width, s.height, s.quality);
  const int frames = s.frames();
  const int root = plan.layout.root_qpos;
  RenderOutputs out = planned;
  out.frames = 0;
  auto count_frame = [&] {
    ++out.frames;
    if (progress) progress(out.frames, n * frames);
  };
  std::vector<RgbImage> tiles;
  RgbImage frame(s.width, s.height);
  std::unique_ptr<VideoWriter> video;
  for (int i = 0; i < n; ++i) {
    if (!video)
      video = std::make_unique<VideoWriter>(planned.videos[s.montage ? 0 : i], s.width, s.height,
                                            s.fps);
    FollowCamera camera;
    Trace trace;
    render_clip(renderer, items[i], replays[i], s, root, camera, trace, frame, *video, count_frame);
    if (!s.montage || i + 1 == n) {
      video->finish();
      video.reset();
    }
    tiles.push_back(poster_tile(renderer, items[i], replays[i], s, root, camera, trace));
  }
  write_file_atomically(planned.poster, encode_png(tile_grid(tiles, kPosterColumns, kPosterGap)));
  return out;
}

}  // namespace ruda
