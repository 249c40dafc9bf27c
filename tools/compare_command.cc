// ruda compare: the same controllers on MuJoCo and on DART, and a report of how they differ.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "engine/controller.h"
#include "engine/evaluation.h"
#include "engine/mujoco_model.h"
#include "engine/render/offscreen_renderer.h"
#include "engine/util/output_folder.h"
#include "engine/util/progress.h"
#include "tasks/compare/compare_report.h"
#include "tasks/render/side_by_side.h"
#include "tasks/run/run_folder.h"
#include "tools/commands.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

struct CompareCommandOptions {
  int random = 0;
  std::string genome_file, run, select = "top:20", out, model;
  std::uint64_t seed = 1;
  int videos = 0;      // side-by-side clips of the first controllers
  bool force = false;  // write into an --out that already holds files
  CompareOptions compare;
  CLI::Option *random_opt = nullptr, *model_opt = nullptr;
};

int run_compare(CompareCommandOptions& o) {
  // checked arguments: one source of controllers, an output that holds nothing yet
  const int sources = (o.random_opt->count() > 0) + !o.genome_file.empty() + !o.run.empty();
  if (sources > 1) throw std::invalid_argument("give one of --random N, --genomes FILE, --run DIR");
  if (!o.run.empty() && o.model_opt->count()) {
    throw std::invalid_argument("--model is not for --run: a run is compared on its own model");
  }
  if (o.random < 1) throw std::invalid_argument("--random must be at least 1");
  // a genome and a result on each engine, at each timestep
  check_batch_fits(o.random,
                   (2 * sizeof(EvaluationResult) + kGenomeSize * sizeof(double)) *
                       std::max<std::size_t>(1, o.compare.timesteps.size()),
                   "--random");
  if (o.videos < 0) throw std::invalid_argument("--video must not be negative");
  if (std::string why; o.videos > 0 && !render_available(&why)) {
    throw std::runtime_error("--video: " + why);
  }
  const std::string dir = o.out.empty() ? timestamped_folder("compare") : o.out;
  check_output_folder(dir, o.force);

  // load the controllers and the model they belong to
  const Controllers controllers =
      load_controllers(o.run, o.select, o.genome_file, o.random, o.seed, o.model);
  const std::vector<Genome>& genomes = controllers.genomes;
  const std::string& source = controllers.source;
  ModelPtr model = load_model(controllers.model);
  if (static_cast<std::size_t>(o.videos) > genomes.size()) {
    throw std::invalid_argument("--video " + std::to_string(o.videos) +
                                " asks for more clips than the " + std::to_string(genomes.size()) +
                                " controllers compared");
  }

  // run both engines at every timestep
  CompareReport report;
  {
    Progress progress("compare",
                      static_cast<double>(std::max<std::size_t>(1, o.compare.timesteps.size())) * 3,
                      "runs");
    report = compare_engines(model.get(), genomes, source, o.compare,
                             [&](int done, int) { progress.update(done); });
  }
  fs::create_directories(dir);
  write_compare_outputs(dir, report);
  std::vector<std::string> clips;
  if (o.videos > 0) {
    std::vector<RenderItem> items;
    for (int k = 0; k < o.videos; ++k) {
      RenderItem item;
      item.genome = genomes[k];
      item.name = "side-by-side-" + std::to_string(k);
      item.label = "controller " + std::to_string(k);
      items.push_back(std::move(item));
    }
    RenderSettings settings;
    settings.width = 960;
    settings.height = 360;
    settings.threads = o.compare.threads;
    settings.dart = o.compare.dart;  // at the model's timestep
    Progress progress("videos", static_cast<double>(o.videos) * settings.frames(), "frames");
    clips = render_side_by_side(model.get(), items, settings, (fs::path(dir) / "videos").string(),
                                [&](int done, int) { progress.update(done); });
  }

  // summary
  std::cout << compare_summary(report) << "\nresults in " << dir
            << " (compare.json, compare.md, *.csv, *.png)\n";
  for (const auto& c : clips) std::cout << "video: " << c << "\n";
  return 0;
}

}  // namespace

CommandAction add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareCommandOptions>();
  o->random = 50;
  CLI::App* sub = app.add_subcommand(
      "compare", "run the same controllers on MuJoCo and DART and report how they differ");
  o->random_opt = sub->add_option("--random", o->random, "random controllers (the default: 50)");
  sub->add_option("--genomes", o->genome_file, "controllers from a genome file (JSON)");
  sub->add_option("--run", o->run, "elites of a finished run");
  sub->add_option("--select", o->select, "which elites of --run (as ruda render)")
      ->capture_default_str();
  sub->add_option("--timestep", o->compare.timesteps,
                  "timesteps to compare at (s), both engines at each; default the model's")
      ->check(CLI::Range(1e-5, 0.1));
  sub->add_option("--collision", o->compare.dart.collision,
                  "DART collision detector: bullet (default), ode, fcl, dart")
      ->check(dart_collision_check())
      ->capture_default_str();
  sub->add_option("--floor", o->compare.dart.floor,
                  "DART's floor: box (default, the lab's: 0.1 m thick below the plane) or plane")
      ->check(dart_floor_check())
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of --random and of --select random:K")
      ->check(seed_check())
      ->capture_default_str();
  sub->add_option("--video", o->videos,
                  "side-by-side clips (MuJoCo left, DART right) of the first K controllers, in "
                  "OUT/videos/")
      ->capture_default_str();
  sub->add_option("--out", o->out, "output folder (default results/compare-DATE)");
  sub->add_flag("--force", o->force,
                "write into an --out that already holds files, replacing ruda's own there");
  add_threads_option(sub, o->compare.threads);
  add_model_option(sub, o->model);
  o->model_opt = sub->get_option("--model");
  return [o] { return run_compare(*o); };
}

}  // namespace ruda
