#include "tasks/compare/engine_compare.h"

#include <omp.h>

#include <chrono>

#include "engine/batch_evaluator.h"
#include "engine/dart/dart_evaluator.h"
#include "engine/mujoco_model.h"
#include "engine/util/elapsed.h"

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

// evaluates and times one batch; returns the results and fills steps/s and evaluations/s
std::vector<EvaluationResult> timed(Evaluator& e, const std::vector<Genome>& genomes,
                                    double* steps_per_s, double* evals_per_s) {
  const auto t0 = Clock::now();
  std::vector<EvaluationResult> results = e.evaluate(genomes);
  const double wall = seconds_since(t0);
  double steps = 0;
  for (const auto& r : results) steps += r.steps;
  *steps_per_s = wall > 0 ? steps / wall : 0;
  *evals_per_s = wall > 0 ? genomes.size() / wall : 0;
  return results;
}

}  // namespace

CompareReport compare_engines(const mjModel* m, const std::vector<Genome>& genomes,
                              const std::string& source, const CompareOptions& o,
                              const std::function<void(int, int)>& progress) {
  CompareReport report;
  report.source = source;
  report.controllers = genomes.size();
  report.collision = o.dart.collision;
  report.floor = o.dart.floor;
  report.threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  const std::vector<double> timesteps =
      o.timesteps.empty() ? std::vector<double>{m->opt.timestep} : o.timesteps;
  const int total = static_cast<int>(timesteps.size()) * 3;
  int done = 0;
  auto advance = [&] {
    if (progress) progress(++done, total);
  };
  for (double dt : timesteps) {
    TimestepComparison c;
    c.timestep = dt;
    ModelPtr model(mj_copyModel(nullptr, m));
    model->opt.timestep = dt;
    BatchEvaluator mujoco(model.get(), report.threads);  // checks the timestep
    DartOptions dart_options = o.dart;
    dart_options.timestep = dt;
    DartEvaluator dart(model.get(), make_dart_model(model.get(), dart_options), report.threads);
    c.mujoco = timed(mujoco, genomes, &c.speed.mujoco_steps_per_s, &c.speed.mujoco_evals_per_s);
    advance();
    c.dart = timed(dart, genomes, &c.speed.dart_steps_per_s, &c.speed.dart_evals_per_s);
    advance();
    c.stats = compare_sets(c.mujoco, c.dart);
    c.reference = run_reference_cases(m, dart_options);
    advance();
    report.timesteps.push_back(std::move(c));
  }
  return report;
}

}  // namespace ruda
