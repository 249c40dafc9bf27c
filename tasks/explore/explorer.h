// ruda explore: a run folder or a sweep folder as pages that open in any browser from disk (no
// server, no network: every script and style is ours, written beside the page).
//
//   run folder   -> OUT/index.html, the run page (run_page.h)
//   sweep folder -> OUT/index.html, the sweep page (sweep_page.h), and OUT/runs/NAME/index.html
#pragma once

#include <functional>
#include <string>

#include "tasks/explore/sweep_page.h"

namespace ruda {

// the videos' look on the explorer's pages: 400 x 300, 3 s at 30 frames/s, the torso's path
RenderSettings explorer_render_settings();

struct ExploreOptions {
  std::string source;      // a run folder or a sweep folder
  std::string out;         // "": SOURCE/explorer
  bool overwrite = false;  // write into an out that already holds files (--force)
  int videos = -1;         // per run page (run_page.h); -1: 3 for a run, 0 for a sweep's runs
  RenderSettings render = explorer_render_settings();
  std::function<void(int, int)> progress;  // render progress of the run being rendered
};

struct ExploreReport {
  std::string page;  // the page to open
  bool sweep = false;
  std::size_t runs = 0, elites = 0, videos = 0;  // run pages written, elites and videos on them
  std::vector<std::string> notes;                // videos not rendered, runs skipped
};

// writes the explorer's pages for options.source; throws std::runtime_error /
// std::invalid_argument naming what is wrong (not a run or sweep folder, an unfinished run, an
// out that holds files without overwrite or holds a symbolic link (output_folder.h), an
// unwritable destination, a render that failed)
ExploreReport explore(const ExploreOptions& options);

}  // namespace ruda
