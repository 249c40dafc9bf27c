// ruda render: elites of a run (or genomes of a file) to MP4 videos and a PNG poster, headless.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "engine/genome_file.h"
#include "engine/util/progress.h"
#include "tasks/render/elite_render.h"
#include "tools/commands.h"

namespace ruda {
namespace {

struct RenderOptions {
  std::string run, genome_file, select = "best", out, model, quality = "standard";
  std::uint64_t seed = 0;
  bool no_trace = false, force = false;
  RenderSettings settings;
  CLI::Option *model_opt = nullptr, *engine_opt = nullptr;
};

int run_render(RenderOptions& o) {
  // checked arguments: a source, a selection, a destination
  if (o.run.empty() == o.genome_file.empty()) {
    throw std::invalid_argument("give either --run DIR or --genome FILE");
  }
  if (!o.run.empty() && o.model_opt->count()) {
    throw std::invalid_argument("--model is for --genome: a run replays with its own model");
  }
  if (!o.genome_file.empty() && o.out.empty()) {
    throw std::invalid_argument("--genome needs --out (a folder, or FILE.mp4)");
  }
  o.settings.trace = !o.no_trace;
  o.settings.quality = parse_render_quality(o.quality);
  o.settings.validate();

  // load the items and the model they were evaluated with
  std::vector<RenderItem> items;
  std::string model_path = o.model;
  if (!o.run.empty()) {
    RunConfig config;
    items = render_items_from_run(o.run, parse_elite_selection(o.select), o.seed, &config);
    model_path = config.model;
    // a run replays on the engine that made it
    if (o.engine_opt->count() && o.settings.engine != config.engine) {
      throw std::invalid_argument("--engine is for --genome: " + o.run + " was run on " +
                                  config.engine + " and replays there");
    }
    o.settings.engine = config.engine;
    o.settings.dart = config.dart_options();
    if (o.out.empty()) o.out = (std::filesystem::path(o.run) / "videos").string();
  } else {
    items = render_items_from_genomes(o.genome_file, read_genome_file(o.genome_file));
  }
  const RenderOutputs planned = plan_render_outputs(o.out, items, o.settings.montage, o.force);
  ModelPtr model = load_model(model_path);

  // run
  const auto t0 = std::chrono::steady_clock::now();
  RenderOutputs written;
  {
    Progress progress("render", static_cast<double>(items.size()) * o.settings.frames(), "frames");
    written = render_elites(model.get(), items, o.settings, planned,
                            [&](int done, int) { progress.update(done); });
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // summary
  for (const auto& v : written.videos) std::printf("video:  %s\n", v.c_str());
  std::printf("poster: %s\n", written.poster.c_str());
  std::printf("%zu behaviour(s), %d frames of %dx%d in %.1f s (%.1f frames/s)\n", items.size(),
              written.frames, o.settings.width, o.settings.height, wall, written.frames / wall);
  return 0;
}

}  // namespace

CommandAction add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "render elites of a run, or genomes of a file, to MP4 and a PNG poster (headless)");
  sub->add_option("--run", o->run, "run folder (its config.json and archive/)");
  sub->add_option("--genome", o->genome_file, "genome file (JSON, as ruda eval reads)");
  sub->add_option("--select", o->select,
                  "elites of the run: best, top:K, index:I,J,..., buffer or random:K")
      ->capture_default_str();
  sub->add_option("--out", o->out,
                  "a folder (default RUN/videos), or FILE.mp4 for one video with FILE.png beside");
  sub->add_flag("--force", o->force, "replace videos and posters that already exist");
  sub->add_option("--width", o->settings.width, "image width (even)")->capture_default_str();
  sub->add_option("--height", o->settings.height, "image height (even)")->capture_default_str();
  sub->add_option("--fps", o->settings.fps, "frames per second")->capture_default_str();
  sub->add_option("--seconds", o->settings.seconds,
                  "clip length per behaviour (past the 3 s episode the controller runs on)")
      ->capture_default_str();
  sub->add_option("--quality", o->quality,
                  "draft (no shadows), standard (shadows) or high (shadows, reflection, 4x "
                  "anti-aliasing; about 3x slower)")
      ->capture_default_str();
  o->engine_opt = sub->add_option("--engine", o->settings.engine,
                                  "engine to replay --genome on: mujoco or dart (a run "
                                  "replays on its own)")
                      ->check(CLI::IsMember(engine_names()))
                      ->capture_default_str();
  sub->add_flag("--montage", o->settings.montage, "one video with the behaviours in turn");
  sub->add_flag("--no-trace", o->no_trace, "do not draw the torso's path on the floor");
  sub->add_option("--seed", o->seed, "seed of --select random:K")
      ->check(seed_check())
      ->capture_default_str();
  add_threads_option(sub, o->settings.threads);
  add_model_option(sub, o->model);
  o->model_opt = sub->get_option("--model");
  return [o] { return run_render(*o); };
}

}  // namespace ruda
