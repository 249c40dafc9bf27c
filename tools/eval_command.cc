// ruda eval: evaluate genomes from a file or random ones and print the results as JSON.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/evaluation.h"
#include "engine/genome_file.h"
#include "engine/random_genomes.h"
#include "engine/result_json.h"
#include "engine/util/atomic_file.h"
#include "engine/util/output_folder.h"
#include "engine/util/progress.h"
#include "tools/commands.h"

namespace ruda {
namespace {

struct EvalOptions {
  std::string model;
  std::string genome_file;
  int random = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  bool summary = false;
  std::string out;  // write every result here; print only the summary
};

int run_eval(const EvalOptions& o) {
  // load; check the output can be written before any work is done
  if (!o.out.empty()) check_new_output_file(o.out);
  // a genome and its result for each: refused before anything is allocated when they cannot fit
  if (o.genome_file.empty()) {
    check_batch_fits(o.random, sizeof(EvaluationResult) + kGenomeSize * sizeof(double), "--random");
  }
  std::vector<Genome> genomes =
      o.genome_file.empty() ? random_genomes(o.seed, o.random) : read_genome_file(o.genome_file);
  ModelPtr model = load_model(o.model);
  BatchEvaluator evaluator(model.get(), o.threads);

  // run: results are consumed from the queue as they finish
  Progress progress("eval", genomes.size(), "evals");
  auto t0 = std::chrono::steady_clock::now();
  evaluator.submit(genomes);
  std::vector<EvaluationResult> results(genomes.size());
  EvaluationResult r;
  size_t done = 0;
  while (evaluator.next(r)) {
    results[r.index] = std::move(r);
    progress.update(++done);
  }
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // summary
  long valid = 0, steps = 0;
  double best_x = -1e300, mean_x = 0, max_speed = 0, max_torque = 0;
  for (const auto& res : results) {
    steps += res.steps;
    if (!res.valid()) continue;
    ++valid;
    mean_x += res.final_pose.x;
    best_x = std::max(best_x, res.final_pose.x);
    max_speed = std::max(max_speed, res.max_joint_speed);
    max_torque = std::max(max_torque, res.max_joint_torque);
  }
  nlohmann::json summary = {
      {"model", o.model},
      {"mujoco_version", mujoco_version()},
      {"timestep", model->opt.timestep},
      {"threads", evaluator.concurrency()},
      {"evaluations", genomes.size()},
      {"valid", valid},
      {"invalid", static_cast<long>(genomes.size()) - valid},
      {"wall_s", wall},
      {"evals_per_s", genomes.size() / wall},
      {"steps_per_s", steps / wall},
      {"mean_final_x", valid ? mean_x / valid : 0.0},
      {"best_final_x", valid ? best_x : 0.0},
      {"max_joint_speed", max_speed},    // rad/s, over valid episodes, joints and steps
      {"max_joint_torque", max_torque},  // N·m, the servos' largest force
  };
  if (o.summary && o.out.empty()) {
    std::cout << summary.dump(2) << "\n";
    return 0;
  }
  nlohmann::json all = summary;
  all["results"] = nlohmann::json::array();
  for (const auto& res : results) all["results"].push_back(result_to_json(res));
  if (o.out.empty()) {
    std::cout << all.dump(2) << "\n";
  } else {
    write_file_atomically(o.out, all.dump(2) + "\n");
    std::cout << summary.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

CommandAction add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand("eval", "evaluate genomes and print the results as JSON");
  auto* file = sub->add_option("--genome", o->genome_file,
                               "JSON file: an array of " + std::to_string(kGenomeSize) +
                                   " numbers, {\"genome\": [...]}, or a list of them ([[...], "
                                   "...] or {\"genomes\": [...]})");
  auto* random = sub->add_option("--random", o->random, "evaluate N random genomes")
                     ->check(CLI::Range(1, 100000000));
  file->excludes(random);
  random->excludes(file);
  sub->add_option("--seed", o->seed, "seed of the random genomes")
      ->check(seed_check())
      ->capture_default_str();
  add_threads_option(sub, o->threads);
  add_model_option(sub, o->model);
  sub->add_flag("--summary", o->summary, "print only the summary, not every result");
  sub->add_option("--out", o->out,
                  "write the summary and every result to this JSON file (atomically) and print "
                  "only the summary");
  sub->callback([sub, file, random] {
    if (!*file && !*random) throw CLI::ValidationError("eval", "give --genome FILE or --random N");
    (void)sub;
  });
  return [o] { return run_eval(*o); };
}

}  // namespace ruda
