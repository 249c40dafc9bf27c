// The timestep study: the same random controllers at several timesteps against a fine reference.
//
// Random closed-loop controllers on a legged robot are chaotic: two runs that differ by rounding
// drift apart within a second. So the study reports three things per timestep: per-controller
// errors early in the episode (0.5 s, where integration error dominates), per-controller errors at
// the end (3 s, where sensitivity dominates), and distribution-level agreement (two-sample
// Kolmogorov-Smirnov statistic of the final distance travelled and of the mean duty factor). A
// "floor" row compares half the reference timestep with the reference: the error no timestep can
// beat, since even two fine timesteps disagree that much.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace ruda {

// median and 90th percentile of one error over the controllers valid at both timesteps
struct ErrorStats {
  double median = 0;
  double p90 = 0;
};

struct ConvergenceRow {
  double timestep = 0;
  double steps_per_s = 0;  // batch evaluation, all threads
  double evals_per_s = 0;
  int invalid = 0;         // controllers invalid at this timestep
  ErrorStats xy_early;     // |torso (x, y) at 0.5 s - reference| in m
  ErrorStats xy;           // |final (x, y) - reference| in m
  ErrorStats yaw;          // |wrap(final yaw - reference)| in rad
  ErrorStats duty;         // mean over legs of |duty factor - reference|
  double ks_distance = 0;  // KS statistic of final |(x, y)| against the reference's
  double ks_duty = 0;      // KS statistic of the mean duty factor against the reference's
  double ks_distance_p = 1, ks_duty_p = 1;  // their p-values (engine/util/kolmogorov_smirnov.h)
  double ks_critical = 1;      // the 5 % critical value for the controllers valid at both timesteps
  double standing_height = 0;  // torso z after 3 s of neutral control (all-zero genome), m
};

struct ConvergenceStudy {
  double reference_timestep = 0;
  int controllers = 0;
  int reference_invalid = 0;
  double reference_standing_height = 0;
  ConvergenceRow floor;              // reference / 2 against the reference
  std::vector<ConvergenceRow> rows;  // in the order of the timesteps asked for
};

// `ruda bench --convergence --json`'s objects
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ErrorStats, median, p90)
void to_json(nlohmann::json& j, const ConvergenceRow& r);
void to_json(nlohmann::json& j, const ConvergenceStudy& s);

// runs `controllers` random genomes (batch `seed`) at reference_dt, reference_dt / 2 and each
// timestep, on copies of m; progress gets the fraction of work done. throws MujocoError for a
// timestep that does not divide the control period
ConvergenceStudy run_convergence_study(const mjModel* m, const std::vector<double>& timesteps,
                                       double reference_dt, int controllers, std::uint64_t seed,
                                       int threads,
                                       const std::function<void(double)>& progress = {});

}  // namespace ruda
