// ruda: batch MuJoCo simulation and quality-diversity experiments on a hexapod.
#include <cstdio>
#include <exception>
#include <map>

#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"ruda: MuJoCo batch simulation and Quality-Diversity (RUDA, AURORA) on a hexapod"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("ruda ") + RUDA_VERSION);

  std::map<CLI::App*, ruda::CommandAction> actions;
  auto add = [&](ruda::CommandAction action) { actions[app.get_subcommands({}).back()] = action; };
  add(ruda::add_eval_command(app));
  add(ruda::add_bench_command(app));
  add(ruda::add_run_command(app));
  add(ruda::add_render_command(app));
  add(ruda::add_compare_command(app));
  add(ruda::add_analyze_command(app));
  add(ruda::add_sweep_command(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    for (auto& [sub, action] : actions) {
      if (sub->parsed()) return action();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ruda: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
