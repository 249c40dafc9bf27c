#include "tasks/hexapod/navigation_resimulation.h"

#include <algorithm>
#include <cmath>

#include "engine/episode.h"
#include "engine/mujoco_model.h"

namespace ruda {

ResimulationReport resimulate_navigation(const NavigationTask& task, const Archive& archive,
                                         const mjModel* m) {
  ResimulationReport rep;
  const NavigationConfig& c = task.config();
  const EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  mj_resetData(m, d.get());
  Displacement pose;  // the robot's real pose
  double total_actions = 0, error_sum = 0;
  for (const auto& [gx, gy] : task.fixed_goals()) {
    int actions = 0;
    double current = std::hypot(pose.x - gx, pose.y - gy);
    while (current > c.tolerance && actions < c.max_actions && !archive.empty()) {
      // choose as composition would, from the real pose
      NavigationConfig one = c;
      one.max_actions = 1;
      one.tolerance = -1;  // always take the best step
      NavigationOutcome choice = NavigationTask(one).navigate(archive, pose, gx, gy);
      if (choice.actions.empty()) break;  // stuck
      const Individual& e = archive.elite(choice.actions.front());
      EvaluationResult r =
          run_episode(m, plan, d.get(), e.genome, actions, EpisodeStart::kContinue);
      ++actions;
      ++rep.actions;
      if (!r.valid()) {
        // the state is unusable: start the robot afresh where it was last seen
        ++rep.invalid_actions;
        mj_resetData(m, d.get());
        continue;
      }
      const Displacement real =
          compose(pose, {r.final_pose_initial.x, r.final_pose_initial.y, r.final_pose_initial.yaw});
      const double error = std::hypot(real.x - choice.x, real.y - choice.y);
      error_sum += error;
      rep.prediction_error_max = std::max(rep.prediction_error_max, error);
      pose = real;
      current = std::hypot(pose.x - gx, pose.y - gy);
    }
    const bool reached = current <= c.tolerance;
    rep.reached += reached;
    total_actions += reached ? actions : c.max_actions;
  }
  rep.task_score = -total_actions / c.goals;
  rep.prediction_error_mean = rep.actions ? error_sum / rep.actions : 0;
  return rep;
}

}  // namespace ruda
