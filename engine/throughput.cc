#include "engine/throughput.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "engine/batch_evaluator.h"
#include "engine/random_genomes.h"

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct BareRound {
  double steps_per_s;
  double contacts_per_step;
};

// each thread steps its own data `steps` times; the data keep their state between rounds
BareRound bare_round(const mjModel* m, std::vector<DataPtr>& data, long steps, std::uint64_t seed) {
  const int threads = static_cast<int>(data.size());
  std::vector<long> contacts(threads, 0);
  auto t0 = Clock::now();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    mjData* d = data[t].get();
    std::mt19937_64 gen(mix_seed(seed + t));
    long ncon = 0;
    for (long s = 0; s < steps; ++s) {
      // testspeed's default control noise: 0.01 times a rough standard normal
      for (int u = 0; u < m->nu; ++u) d->ctrl[u] = 0.01 * (unit_double(gen()) - 0.5) * 3.46;
      mj_step(m, d);
      ncon += d->ncon;
    }
    contacts[t] = ncon;
  }
  double wall = seconds_since(t0);
  double total = static_cast<double>(steps) * threads;
  long ncon = 0;
  for (long c : contacts) ncon += c;
  return {total / wall, ncon / total};
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double pos = q * (v.size() - 1);
  size_t lo = static_cast<size_t>(std::floor(pos));
  size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

ThroughputReport measure_throughput(const mjModel* m, int threads, double seconds,
                                    std::uint64_t seed,
                                    const std::function<void(double)>& progress) {
  BatchEvaluator evaluator(m, threads);
  const EpisodePlan& plan = evaluator.plan();
  ThroughputReport rep;
  rep.threads = evaluator.concurrency();
  rep.timestep = m->opt.timestep;

  // bare data: reset once, like testspeed
  std::vector<DataPtr> data;
  for (int t = 0; t < rep.threads; ++t) {
    data.push_back(make_data(m));
    mj_resetData(m, data.back().get());
  }

  // a round is 16 episodes per thread, about half a second at 50 k steps/s
  const int per_round = 16 * rep.threads;
  const long bare_steps = 16L * plan.total_steps;
  std::vector<double> eval_rates, step_rates, bare_rates, bare_contacts;
  double eval_contacts = 0;
  long eval_steps = 0;
  auto start = Clock::now();
  for (int round = 0; round < 3 || seconds_since(start) < seconds; ++round) {
    BareRound b = bare_round(m, data, bare_steps, seed + round);
    bare_rates.push_back(b.steps_per_s);
    bare_contacts.push_back(b.contacts_per_step);

    std::vector<Genome> genomes = random_genomes(mix_seed(seed) + round, per_round);
    auto t0 = Clock::now();
    std::vector<EvaluationResult> results = evaluator.evaluate(genomes);
    double wall = seconds_since(t0);
    long steps = 0;
    for (const auto& r : results) {
      steps += r.steps;
      eval_contacts += r.mean_contacts * r.steps;
    }
    eval_steps += steps;
    eval_rates.push_back(per_round / wall);
    step_rates.push_back(steps / wall);
    rep.evaluations += per_round;
    rep.rounds = round + 1;
    if (progress) progress(std::min(1.0, seconds_since(start) / seconds));
  }
  rep.steps_per_s = median(step_rates);
  rep.evals_per_s = median(eval_rates);
  rep.contacts_per_step = eval_steps ? eval_contacts / eval_steps : 0;
  rep.bare_steps_per_s = median(bare_rates);
  rep.bare_contacts_per_step = median(bare_contacts);
  return rep;
}

}  // namespace ruda
