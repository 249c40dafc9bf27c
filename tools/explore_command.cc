// ruda explore: a run or sweep folder as HTML pages that open from disk (tasks/explore/).
#include <cstdio>
#include <memory>

#include "engine/util/progress.h"
#include "tasks/explore/explorer.h"
#include "tools/commands.h"

namespace ruda {
namespace {

int run_explore(ExploreOptions& o) {
  // run: rendering shows its frames on a terminal
  std::unique_ptr<Progress> progress;
  o.progress = [&](int done, int total) {
    if (!progress) progress = std::make_unique<Progress>("explore: videos", total, "frames");
    progress->update(done);
    if (done >= total) progress.reset();
  };
  const ExploreReport r = explore(o);
  progress.reset();

  // summary
  for (const auto& note : r.notes) std::printf("note:   %s\n", note.c_str());
  if (r.sweep) {
    std::printf("%zu run page(s), %zu elites, %zu video(s)\n", r.runs, r.elites, r.videos);
  } else {
    std::printf("%zu elites, %zu video(s)\n", r.elites, r.videos);
  }
  std::printf("page:   %s\n", r.page.c_str());
  return 0;
}

}  // namespace

CommandAction add_explore_command(CLI::App& app) {
  auto o = std::make_shared<ExploreOptions>();
  CLI::App* sub = app.add_subcommand(
      "explore",
      "write HTML pages of a run (scatter of the archive, curves, elite videos) or of a sweep "
      "(analysis tables, figures, claims, run pages) that open in a browser from disk");
  sub->add_option("folder", o->source, "a run folder, or a sweep folder (ruda sweep, reproduce)")
      ->required();
  sub->add_option("--out", o->out, "where the pages go (default FOLDER/explorer)");
  sub->add_flag("--force", o->overwrite,
                "write into an --out that already holds files (an earlier explorer's pages), "
                "replacing ruda's own there");
  sub->add_option("--videos", o->videos,
                  "videos per run page: the K best elites by task score and the buffer's K best "
                  "(default 3 for a run, 0 for a sweep's runs)");
  add_threads_option(sub, o->render.threads);
  return [o] { return run_explore(*o); };
}

}  // namespace ruda
