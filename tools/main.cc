// ruda: batch MuJoCo simulation and quality-diversity experiments on a hexapod.
//
// Under mpirun or srun, rank 0 runs the command and every other rank serves it evaluations
// (engine/mpi_worker.h); `run`, `sweep`, `reproduce` and `bench --mpi` use them, other commands
// refuse.
#include <csignal>
#include <cstdio>
#include <exception>
#include <map>

#include "engine/mpi/mpi_session.h"
#include "engine/mpi/mpi_worker.h"
#include "engine/util/build_info.h"
#include "tools/commands.h"

namespace {

// the --threads a worker rank uses: the command's own, 0 (every core it may use) if not given
int worker_threads(CLI::App* sub) {
  const CLI::Option* threads = sub->get_option_no_throw("--threads");
  return threads && threads->count() ? threads->as<int>() : 0;
}

int serve_as_worker(CLI::App* sub) {
  try {
    ruda::serve_mpi_worker(worker_threads(sub));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ruda: error: MPI rank %d on %s: %s\n", ruda::mpi_world().rank,
                 ruda::mpi_world().host.c_str(), e.what());
    ruda::mpi_abort(1);
  }
  ruda::mpi_finish();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // a file-size limit (ulimit -f) then fails the write with EFBIG, which is reported as an
  // error like a full disk, instead of killing the process mid-write
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"ruda: MuJoCo batch simulation and Quality-Diversity (RUDA, AURORA) on a hexapod"};
  app.require_subcommand(1);
  app.set_version_flag("--version", ruda::build_summary());

  std::map<CLI::App*, ruda::CommandAction> actions;
  auto add = [&](ruda::CommandAction action) { actions[app.get_subcommands({}).back()] = action; };
  add(ruda::add_eval_command(app));
  add(ruda::add_bench_command(app));
  add(ruda::add_run_command(app));
  add(ruda::add_render_command(app));
  add(ruda::add_compare_command(app));
  add(ruda::add_analyze_command(app));
  add(ruda::add_sweep_command(app));
  add(ruda::add_reproduce_command(app));
  add(ruda::add_explore_command(app));
  add(ruda::add_ladder_command(app));

  // every rank parses the same command line, so a mistake is reported before MPI starts
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // wrong usage: one line, and status 2 (errors met while working exit with 1)
    std::fprintf(stderr, "ruda: error: %s (--help lists the options)\n", e.what());
    return 2;
  }

  int code = 1;
  try {
    ruda::mpi_start(&argc, &argv);
    for (auto& [sub, action] : actions) {
      if (!sub->parsed()) continue;
      const std::string name = sub->get_name();
      if (ruda::mpi_world().size > 1 && name != "run" && name != "sweep" && name != "reproduce" &&
          name != "bench") {
        throw std::runtime_error("ruda " + name +
                                 " does not use MPI: start it without mpirun or srun");
      }
      if (ruda::mpi_world().rank != 0) return serve_as_worker(sub);
      code = action();
    }
  } catch (const std::exception& e) {
    // said once, by rank 0, when every rank finds the same mistake
    if (ruda::mpi_world().rank == 0) std::fprintf(stderr, "ruda: error: %s\n", e.what());
    code = 1;
  }
  // workers still holding genomes (an error mid-batch) cannot be stopped politely
  if (ruda::mpi_work_outstanding()) ruda::mpi_abort(code ? code : 1);
  ruda::mpi_finish();
  return code;
}
