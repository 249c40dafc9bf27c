#include "engine/bench/convergence.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/batch_evaluator.h"
#include "engine/bench/throughput.h"
#include "engine/controller.h"
#include "engine/orientation.h"
#include "engine/random_genomes.h"
#include "engine/util/elapsed.h"
#include "engine/util/kolmogorov_smirnov.h"
#include "engine/util/quantiles.h"

namespace ruda {
namespace {

constexpr int kEarlySample = 4;  // the 10 Hz sample at t = 0.5 s

struct TimedResults {
  std::vector<EvaluationResult> results;  // the controllers, then the neutral genome
  double wall_s = 0;
};

TimedResults evaluate_at(const mjModel* base, double dt, const std::vector<Genome>& genomes,
                         int threads) {
  ModelPtr m(mj_copyModel(nullptr, base));
  if (!m) throw MujocoError("cannot copy the model");
  m->opt.timestep = dt;
  BatchEvaluator evaluator(m.get(), threads);
  auto t0 = std::chrono::steady_clock::now();
  TimedResults out{evaluator.evaluate(genomes), 0};
  out.wall_s = seconds_since(t0);
  return out;
}

double mean_duty(const EvaluationResult& r) {
  double sum = 0;
  for (double v : r.duty_factor) sum += v;
  return sum / kLegs;
}

ErrorStats stats(const std::vector<double>& v) { return {median(v), quantile(v, 0.9)}; }

ConvergenceRow compare(double dt, const TimedResults& run, const TimedResults& ref,
                       int controllers) {
  ConvergenceRow row;
  row.timestep = dt;
  long steps = 0;
  std::vector<double> xy_early, xy, yaw, duty, dist_a, dist_b, duty_a, duty_b;
  for (int i = 0; i < controllers; ++i) {
    const EvaluationResult& a = run.results[i];
    const EvaluationResult& b = ref.results[i];
    steps += a.steps;
    if (!a.valid()) ++row.invalid;
    if (!a.valid() || !b.valid()) continue;
    auto at = [](const EvaluationResult& r, int stream) {
      return r.streams[stream * kSamples + kEarlySample];
    };
    xy_early.push_back(std::hypot(at(a, 12) - at(b, 12), at(a, 13) - at(b, 13)));
    xy.push_back(std::hypot(a.final_pose.x - b.final_pose.x, a.final_pose.y - b.final_pose.y));
    yaw.push_back(std::abs(wrap_angle(a.final_pose.yaw - b.final_pose.yaw)));
    double dsum = 0;
    for (int l = 0; l < kLegs; ++l) dsum += std::abs(a.duty_factor[l] - b.duty_factor[l]);
    duty.push_back(dsum / kLegs);
    dist_a.push_back(std::hypot(a.final_pose.x, a.final_pose.y));
    dist_b.push_back(std::hypot(b.final_pose.x, b.final_pose.y));
    duty_a.push_back(mean_duty(a));
    duty_b.push_back(mean_duty(b));
  }
  row.steps_per_s = steps / run.wall_s;
  row.evals_per_s = controllers / run.wall_s;
  row.xy_early = stats(xy_early);
  row.xy = stats(xy);
  row.yaw = stats(yaw);
  row.duty = stats(duty);
  row.ks_distance = ks_statistic(dist_a, dist_b);
  row.ks_duty = ks_statistic(duty_a, duty_b);
  const std::size_t n = dist_a.size();
  row.ks_distance_p = ks_p_value(row.ks_distance, n, n);
  row.ks_duty_p = ks_p_value(row.ks_duty, n, n);
  row.ks_critical = ks_critical_value(n, n);
  row.standing_height = run.results.back().final_pose.z;
  return row;
}

}  // namespace

ConvergenceStudy run_convergence_study(const mjModel* m, const std::vector<double>& timesteps,
                                       double reference_dt, int controllers, std::uint64_t seed,
                                       int threads, const std::function<void(double)>& progress) {
  std::vector<Genome> genomes = random_genomes(seed, controllers);
  genomes.push_back(Genome(kGenomeSize, 0.0));  // neutral control: every target mid-range

  // work is proportional to 1 / dt
  const double floor_dt = reference_dt / 2;
  double total_work = 1 / reference_dt + 1 / floor_dt, done = 0;
  for (double dt : timesteps) total_work += 1 / dt;
  auto advance = [&](double dt) {
    done += 1 / dt;
    if (progress) progress(done / total_work);
  };

  ConvergenceStudy study;
  study.reference_timestep = reference_dt;
  study.controllers = controllers;
  TimedResults ref = evaluate_at(m, reference_dt, genomes, threads);
  for (int i = 0; i < controllers; ++i) study.reference_invalid += !ref.results[i].valid();
  study.reference_standing_height = ref.results.back().final_pose.z;
  advance(reference_dt);

  study.floor = compare(floor_dt, evaluate_at(m, floor_dt, genomes, threads), ref, controllers);
  advance(floor_dt);
  for (double dt : timesteps) {
    study.rows.push_back(compare(dt, evaluate_at(m, dt, genomes, threads), ref, controllers));
    advance(dt);
  }
  return study;
}

void to_json(nlohmann::json& j, const ConvergenceRow& r) {
  j = {{"timestep", r.timestep},
       {"steps_per_s", r.steps_per_s},
       {"evals_per_s", r.evals_per_s},
       {"invalid", r.invalid},
       {"xy_error_0_5s", r.xy_early},
       {"xy_error", r.xy},
       {"yaw_error", r.yaw},
       {"duty_error", r.duty},
       {"ks_distance", r.ks_distance},
       {"ks_duty", r.ks_duty},
       {"ks_distance_p", r.ks_distance_p},
       {"ks_duty_p", r.ks_duty_p},
       {"ks_critical_5pct", r.ks_critical},
       {"standing_height", r.standing_height}};
}

void to_json(nlohmann::json& j, const ConvergenceStudy& s) {
  j = {{"reference_timestep", s.reference_timestep},
       {"controllers", s.controllers},
       {"reference_invalid", s.reference_invalid},
       {"reference_standing_height", s.reference_standing_height},
       {"floor", s.floor},
       {"rows", s.rows}};
}

}  // namespace ruda
