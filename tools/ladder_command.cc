// ruda ladder: how the paper's claims move with scale, from grids of ruda reproduce at
// increasing evaluations a run (tasks/analysis/scale_ladder.h).
#include <cstdio>
#include <memory>

#include "engine/util/output_folder.h"
#include "tasks/analysis/scale_ladder.h"
#include "tools/commands.h"

namespace ruda {
namespace {

struct LadderOptions {
  std::vector<std::string> grids, claims;
  std::string out = "results/ladder";
  bool force = false;
};

int run_ladder(const LadderOptions& o) {
  check_output_folder(o.out, o.force);
  const ScaleLadder ladder = read_scale_ladder(o.grids, o.claims);
  for (const auto& r : ladder.rungs) {
    std::printf("grid:   %s (%zu runs, %.0f evaluations a run)\n", r.folder.c_str(), r.runs,
                r.evaluations);
  }
  for (const auto& f : write_scale_ladder(ladder, o.out)) std::printf("wrote:  %s\n", f.c_str());
  return 0;
}

}  // namespace

CommandAction add_ladder_command(CLI::App& app) {
  auto o = std::make_shared<LadderOptions>();
  CLI::App* sub = app.add_subcommand(
      "ladder",
      "how the paper's claims move with scale: grids of ruda reproduce at increasing "
      "evaluations a run, side by side (ladder.md, ladder.csv, a figure per claim)");
  sub->add_option("grids", o->grids, "two or more ruda reproduce folders (their claims.json)")
      ->required()
      ->expected(2, -1);
  sub->add_option("--claims", o->claims, "claims to follow (default: every claim of the grids)")
      ->delimiter(',');
  sub->add_option("--out", o->out, "output folder (default results/ladder)");
  sub->add_flag("--force", o->force,
                "write into an --out that already holds files (an earlier ladder's), replacing "
                "ruda's own there");
  return [o] { return run_ladder(*o); };
}

}  // namespace ruda
