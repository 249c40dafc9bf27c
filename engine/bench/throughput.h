// Throughput of the engine against bare stepping of the same model, measured side by side.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
  double solver_iterations = 0;  // the constraint solver's, per physics step (first round)

  // bare mj_step of the same model, as mujoco-testspeed steps it: each thread resets its own
  // mjData, then steps it 20000 times with testspeed's control noise, in the engine's
  // floating-point mode. The model's velocity actuators and friction loss as MuJoCo applies them:
  // not the servo, the cost of MuJoCo's own step of this robot
  double mj_step_steps_per_s = 0;
  double mj_step_contacts_per_step = 0;
  double mj_step_solver_iterations = 0;

  // bare stepping as mujoco-testspeed does it, with the engine's physics step (servo_step.h):
  // each thread resets its own mjData, then steps it 20000 times with small velocity commands
  // (the robot stands), no controller, no recording; in the engine's floating-point mode
  // (float_mode.h), which testspeed lacks
  double bare_steps_per_s = 0;
  double bare_contacts_per_step = 0;
  double bare_solver_iterations = 0;

  // the engine on the bare loop's workload: neutral controllers (the robot stands, as in the
  // bare loop), so the ratio to bare stepping isolates the engine's own overhead
  double neutral_steps_per_s = 0;
  double neutral_contacts_per_step = 0;

  // `mujoco-testspeed MODEL 20000 threads` run as a process in each round (0 when not asked for
  // or not installed): MuJoCo's own mj_step, which lacks the engine's floating-point mode and
  // applies the model's velocity actuators explicitly (a reference for mj_step's cost only)
  double testspeed_steps_per_s = 0;
  // the same on MuJoCo's own humanoid (kHumanoidModel, from libmujoco-samples; 0 when absent):
  // a yardstick of this machine's MuJoCo, measured in the same rounds
  double humanoid_testspeed_steps_per_s = 0;

  // the engine against bare mj_step: what the servo, the controller and the recording cost
  double ratio_to_mj_step() const {
    return mj_step_steps_per_s > 0 ? steps_per_s / mj_step_steps_per_s : 0;
  }
  double ratio() const { return bare_steps_per_s > 0 ? steps_per_s / bare_steps_per_s : 0; }
  double neutral_ratio() const {
    return bare_steps_per_s > 0 ? neutral_steps_per_s / bare_steps_per_s : 0;
  }
};

// `ruda bench --json`'s object: every figure, the ratios with them
void to_json(nlohmann::json& j, const ThroughputReport& r);

// MuJoCo's humanoid as Debian's libmujoco-samples installs it
inline constexpr const char* kHumanoidModel = "/usr/share/mujoco/model/humanoid/humanoid.xml";

// alternates rounds of bare mj_step, bare servo steps, random and neutral batch evaluation
// for about `seconds` in all, at least 3 rounds of each; progress gets the fraction done
// testspeed_model: when not empty, also runs mujoco-testspeed on that file and on the humanoid
// in every round
ThroughputReport measure_throughput(const mjModel* m, int threads, double seconds,
                                    std::uint64_t seed, const std::string& testspeed_model = "",
                                    const std::function<void(double)>& progress = {});

// total steps/s printed by `mujoco-testspeed model steps threads`; 0 if it cannot be run
double run_mujoco_testspeed(const std::string& model, long steps, int threads);

}  // namespace ruda
