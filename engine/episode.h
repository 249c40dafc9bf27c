// One episode: reset an mjData, run the controller for 3 s, record what the tasks need.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <span>
#include <vector>

#include "engine/episode_simulator.h"
#include "engine/evaluation.h"
#include "engine/hexapod.h"
#include "engine/servo.h"

namespace ruda {

inline constexpr double kEpisodeSeconds = 3.0;
inline constexpr double kControlHz = 50.0;
inline constexpr double kRecordHz = 10.0;

// limits beyond which an episode is called unstable: no servo-driven 2.5 kg robot leaves the
// ground by a metre or moves 10 m in 3 s
inline constexpr double kMaxTorsoHeight = 1.0;        // m above the floor
inline constexpr double kMaxHorizontalTravel = 10.0;  // m from the start

// the step counts an episode uses, derived from the model's timestep; immutable, shared
struct EpisodePlan {
  double timestep = 0;
  int total_steps = 0;    // kEpisodeSeconds / timestep
  int control_every = 0;  // steps between controller updates (50 Hz)
  int record_every = 0;   // steps between stream samples (10 Hz)
  HexapodLayout layout;
  ServoParameters servo;  // the joints' velocity servo, from the model
};

// checks that the timestep (the model's, or `timestep` when positive) divides the control and
// record periods and that the model has the hexapod's parts and servo; throws MujocoError if not
EpisodePlan make_episode_plan(const mjModel* m, double timestep = 0);

// how an episode begins: from the model's initial state (every evaluation), or from wherever
// d's last episode left the robot (re-simulating a sequence of actions, as navigation does)
enum class EpisodeStart { kReset, kContinue };

// runs the genome's controller for one episode on d (reset first by default, so d's history
// does not matter) and returns what it recorded, tagged with index; poses "in the initial frame"
// are relative to the episode's own start. never throws: trouble becomes a status with a
// reason. safe from many threads at once, each with its own d. when qpos_trace is given, the
// state at the start and after every step is appended to it (nq values per state: replays)
EvaluationResult run_episode(const mjModel* m, const EpisodePlan& plan, mjData* d,
                             std::span<const double> genome, std::int64_t index,
                             EpisodeStart start = EpisodeStart::kReset,
                             std::vector<double>* qpos_trace = nullptr);

// the same episode on any engine (see episode_simulator.h); plan.timestep must be the engine's
EvaluationResult run_episode(EpisodeSimulator& sim, const EpisodePlan& plan,
                             std::span<const double> genome, std::int64_t index,
                             EpisodeStart start = EpisodeStart::kReset,
                             std::vector<double>* qpos_trace = nullptr);

// the controller's inputs read from a joint state in MuJoCo's layout (see controller.h for the
// scaling)
void read_controller_inputs(const EpisodePlan& plan, const double* qpos, const double* qvel,
                            double* inputs24);

}  // namespace ruda
