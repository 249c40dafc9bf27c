// Throughput of the engine against bare mj_step on the same model, measured side by side.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>

namespace ruda {

struct ThroughputReport {
  int threads = 0;
  double timestep = 0;
  int rounds = 0;  // alternating rounds of each kind; rates are medians over rounds
  long evaluations = 0;

  // the engine: random controllers through the batch evaluator
  double steps_per_s = 0;
  double evals_per_s = 0;
  double contacts_per_step = 0;

  // bare stepping as mujoco-testspeed does it: each thread mj_step's its own mjData with small
  // control noise (the robot mostly stands), no controller, no recording, no resets
  double bare_steps_per_s = 0;
  double bare_contacts_per_step = 0;

  double ratio() const { return bare_steps_per_s > 0 ? steps_per_s / bare_steps_per_s : 0; }
};

// alternates rounds of bare stepping and of batch evaluation (the same number of mj_step calls)
// for about `seconds` in all, at least 3 rounds of each; progress gets the fraction done
ThroughputReport measure_throughput(const mjModel* m, int threads, double seconds,
                                    std::uint64_t seed,
                                    const std::function<void(double)>& progress = {});

// the median of values (by copy); 0 when empty
double median(std::vector<double> values);

// the q-quantile (0..1) of values, linear interpolation between order statistics; 0 when empty
double quantile(std::vector<double> values, double q);

}  // namespace ruda
