#include "engine/bench/throughput.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/episode.h"
#include "engine/float_mode.h"
#include "engine/mujoco_simulator.h"
#include "engine/random_genomes.h"
#include "engine/servo_step.h"
#include "engine/util/child_process.h"
#include "engine/util/elapsed.h"
#include "engine/util/quantiles.h"

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

struct BareRound {
  double steps_per_s;
  double contacts_per_step;
  double solver_iterations_per_step;
};

// what `mujoco-testspeed MODEL steps threads` does: each thread resets its own data once and
// steps it `steps` times with testspeed's control noise (0.01 times a rough standard normal),
// no controller, no recording, in the engine's floating-point mode (float_mode.h), which
// testspeed lacks. servo: the engine's physics step (servo_step.h); otherwise plain mj_step,
// which applies the model's velocity actuators and friction loss as MuJoCo does
BareRound bare_round(const mjModel* m, const ServoParameters* servo, std::vector<DataPtr>& data,
                     long steps, std::uint64_t seed) {
  const int threads = static_cast<int>(data.size());
  std::vector<long> contacts(threads, 0), iterations(threads, 0);
  auto t0 = Clock::now();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    mjData* d = data[t].get();
    FlushSubnormals float_mode;
    mj_resetData(m, d);
    ServoWorkspace workspace;
    std::mt19937_64 gen(mix_seed(seed + t));
    long ncon = 0, iters = 0;
    for (long s = 0; s < steps; ++s) {
      for (int u = 0; u < m->nu; ++u) d->ctrl[u] = 0.01 * (unit_double(gen()) - 0.5) * 3.46;
      if (servo) {
        servo_step(m, d, *servo, workspace);
      } else {
        mj_step(m, d);
      }
      ncon += d->ncon;
      iters += d->solver_iter;
    }
    contacts[t] = ncon;
    iterations[t] = iters;
  }
  double wall = seconds_since(t0);
  double total = static_cast<double>(steps) * threads;
  long ncon = 0, iters = 0;
  for (int t = 0; t < threads; ++t) {
    ncon += contacts[t];
    iters += iterations[t];
  }
  return {total / wall, ncon / total, iters / total};
}

// the constraint solver's iterations per physics step of the engine's episodes on genomes
// (untimed: the count is the same whatever the timing)
double engine_solver_iterations(const mjModel* m, const EpisodePlan& plan,
                                std::vector<DataPtr>& data, const std::vector<Genome>& genomes) {
  const int threads = static_cast<int>(data.size());
  std::vector<long> steps(threads, 0), iterations(threads, 0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const int t = omp_get_thread_num();
    FlushSubnormals float_mode;
    MujocoSimulator sim(m, plan, data[t].get());
    run_episode(sim, plan, genomes[i], static_cast<std::int64_t>(i));
    steps[t] += sim.servo().steps;
    iterations[t] += sim.servo().solver_iterations;
  }
  long total_steps = 0, total_iterations = 0;
  for (int t = 0; t < threads; ++t) {
    total_steps += steps[t];
    total_iterations += iterations[t];
  }
  return total_steps ? static_cast<double>(total_iterations) / total_steps : 0;
}

struct EvalRound {
  double evals_per_s;
  double steps_per_s;
  long steps;
  double contacts;  // summed over steps
};

EvalRound eval_round(Evaluator& evaluator, const std::vector<Genome>& genomes) {
  auto t0 = Clock::now();
  std::vector<EvaluationResult> results = evaluator.evaluate(genomes);
  double wall = seconds_since(t0);
  EvalRound r{genomes.size() / wall, 0, 0, 0};
  for (const auto& res : results) {
    r.steps += res.steps;
    r.contacts += res.mean_contacts * res.steps;
  }
  r.steps_per_s = r.steps / wall;
  return r;
}

}  // namespace

double run_mujoco_testspeed(const std::string& model, long steps, int threads) {
  ChildOutput run;
  try {
    run =
        run_capturing({"mujoco-testspeed", model, std::to_string(steps), std::to_string(threads)});
  } catch (const ChildError&) {
    return 0;  // not installed: the column stays empty
  }
  if (run.status != 0) return 0;
  // "Total steps per second : N" with several threads, "Steps per second : N" with one; the
  // first such line is the total
  const std::size_t p = run.out.find("teps per second");
  const std::size_t colon = p == std::string::npos ? p : run.out.find(':', p);
  return colon == std::string::npos ? 0 : std::atof(run.out.c_str() + colon + 1);
}

ThroughputReport measure_throughput(const mjModel* m, int threads, double seconds,
                                    std::uint64_t seed, const std::string& testspeed_model,
                                    const std::function<void(double)>& progress) {
  BatchEvaluator evaluator(m, threads);
  ThroughputReport rep;
  rep.threads = evaluator.concurrency();
  rep.timestep = m->opt.timestep;

  std::vector<DataPtr> data;
  for (int t = 0; t < rep.threads; ++t) data.push_back(make_data(m));
  const EpisodePlan plan = make_episode_plan(m);

  // a round: 16 episodes per thread, and 20000 bare steps per thread (the testspeed
  // command); about half a second each at 50 k steps/s per thread
  const int per_round = 16 * rep.threads;
  const long bare_steps = 20000;
  const std::vector<Genome> neutral(per_round, Genome(kGenomeSize, 0.0));
  std::vector<double> eval_rates, step_rates, neutral_rates, bare_rates, bare_contacts, testspeed,
      humanoid, mj_step_rates, mj_step_contacts;
  double bare_iterations = 0, mj_step_iterations = 0;
  double eval_contacts = 0, neutral_contacts = 0;
  long eval_steps = 0, neutral_steps = 0;
  auto start = Clock::now();
  for (int round = 0; round < 3 || seconds_since(start) < seconds; ++round) {
    BareRound b = bare_round(m, &plan.servo, data, bare_steps, seed + round);
    bare_rates.push_back(b.steps_per_s);
    bare_contacts.push_back(b.contacts_per_step);
    bare_iterations += b.solver_iterations_per_step;

    BareRound p = bare_round(m, nullptr, data, bare_steps, seed + round);
    mj_step_rates.push_back(p.steps_per_s);
    mj_step_contacts.push_back(p.contacts_per_step);
    mj_step_iterations += p.solver_iterations_per_step;

    EvalRound e = eval_round(evaluator, random_genomes(mix_seed(seed) + round, per_round));
    eval_rates.push_back(e.evals_per_s);
    step_rates.push_back(e.steps_per_s);
    eval_steps += e.steps;
    eval_contacts += e.contacts;
    rep.evaluations += per_round;

    EvalRound n = eval_round(evaluator, neutral);
    neutral_rates.push_back(n.steps_per_s);
    neutral_steps += n.steps;
    neutral_contacts += n.contacts;

    if (!testspeed_model.empty()) {
      testspeed.push_back(run_mujoco_testspeed(testspeed_model, bare_steps, rep.threads));
      humanoid.push_back(run_mujoco_testspeed(kHumanoidModel, bare_steps, rep.threads));
    }

    rep.rounds = round + 1;
    if (progress) progress(std::min(1.0, seconds_since(start) / seconds));
  }
  rep.steps_per_s = median(step_rates);
  rep.evals_per_s = median(eval_rates);
  rep.contacts_per_step = eval_steps ? eval_contacts / eval_steps : 0;
  rep.neutral_steps_per_s = median(neutral_rates);
  rep.neutral_contacts_per_step = neutral_steps ? neutral_contacts / neutral_steps : 0;
  rep.bare_steps_per_s = median(bare_rates);
  rep.bare_contacts_per_step = median(bare_contacts);
  rep.bare_solver_iterations = bare_iterations / rep.rounds;
  rep.mj_step_steps_per_s = median(mj_step_rates);
  rep.mj_step_contacts_per_step = median(mj_step_contacts);
  rep.mj_step_solver_iterations = mj_step_iterations / rep.rounds;
  rep.testspeed_steps_per_s = testspeed.empty() ? 0 : median(testspeed);
  rep.humanoid_testspeed_steps_per_s = humanoid.empty() ? 0 : median(humanoid);
  // the first round's random controllers again, counting the solver's iterations
  rep.solver_iterations =
      engine_solver_iterations(m, plan, data, random_genomes(mix_seed(seed), per_round));
  return rep;
}

void to_json(nlohmann::json& j, const ThroughputReport& r) {
  j = {{"steps_per_s", r.steps_per_s},
       {"evals_per_s", r.evals_per_s},
       {"threads", r.threads},
       {"timestep", r.timestep},
       {"contacts_per_step", r.contacts_per_step},
       {"solver_iterations_per_step", r.solver_iterations},
       {"mj_step_steps_per_s", r.mj_step_steps_per_s},
       {"mj_step_contacts_per_step", r.mj_step_contacts_per_step},
       {"mj_step_solver_iterations_per_step", r.mj_step_solver_iterations},
       {"ratio_to_mj_step", r.ratio_to_mj_step()},
       {"bare_steps_per_s", r.bare_steps_per_s},
       {"bare_solver_iterations_per_step", r.bare_solver_iterations},
       {"bare_contacts_per_step", r.bare_contacts_per_step},
       {"ratio_to_bare", r.ratio()},
       {"neutral_steps_per_s", r.neutral_steps_per_s},
       {"neutral_contacts_per_step", r.neutral_contacts_per_step},
       {"neutral_ratio_to_bare", r.neutral_ratio()},
       {"rounds", r.rounds},
       {"testspeed_steps_per_s", r.testspeed_steps_per_s},
       {"humanoid_testspeed_steps_per_s", r.humanoid_testspeed_steps_per_s},
       {"evaluations", r.evaluations}};
}

}  // namespace ruda
