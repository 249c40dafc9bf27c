#include "tasks/explore/explorer.h"

#include <filesystem>

#include "engine/util/output_folder.h"
#include "tasks/run/run_folder.h"

namespace ruda {

RenderSettings explorer_render_settings() {
  RenderSettings s;
  s.width = 400;
  s.height = 300;
  s.fps = 30;
  s.seconds = 3.0;
  return s;
}

ExploreReport explore(const ExploreOptions& o) {
  namespace fs = std::filesystem;
  // checked arguments: a source of a known kind, videos in range
  if (!fs::is_directory(o.source)) throw std::runtime_error(o.source + " is not a folder");
  if (o.videos < -1) throw std::invalid_argument("--videos must be 0 or more");
  o.render.validate();
  const bool sweep = is_sweep_folder(o.source);
  if (!sweep && !RunFolder(o.source).is_run()) {
    throw std::runtime_error(o.source + " is neither a run folder (" + RunFolder::kConfig +
                             ") nor a sweep " + "folder (runs/)");
  }
  const std::string out =
      o.out.empty() ? (fs::path(o.source) / "explorer").lexically_normal().string() : o.out;
  check_output_folder(out, o.overwrite);

  RunPageOptions run;
  run.render = o.render;
  run.progress = o.progress;
  ExploreReport report;
  report.sweep = sweep;
  if (!sweep) {
    run.videos = o.videos < 0 ? 3 : o.videos;
    const RunPageReport r = write_run_page(o.source, out, run);
    report.page = r.page;
    report.runs = 1;
    report.elites = r.elites;
    report.videos = r.videos.size();
    if (!r.video_note.empty()) report.notes.push_back(r.video_note);
    return report;
  }
  run.videos = o.videos < 0 ? 0 : o.videos;
  const SweepPageReport s = write_sweep_page(o.source, out, run);
  report.page = s.page;
  report.runs = s.runs.size();
  for (const auto& r : s.runs) {
    report.elites += r.elites;
    report.videos += r.videos.size();
  }
  if (!s.runs.empty() && !s.runs.front().video_note.empty())
    report.notes.push_back("run pages: " + s.runs.front().video_note);
  for (const auto& skipped : s.skipped) report.notes.push_back("no page for " + skipped);
  if (!s.has_analysis)
    report.notes.push_back("no analysis/report.md: run ruda analyze on the sweep for its tables");
  return report;
}

}  // namespace ruda
