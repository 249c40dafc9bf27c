// The downstream tasks (the paper's Table 1): a task solver, a task score and a container score.
//
//   navigation  solver: greedy path to a random goal 5 m away composing stored displacements;
//               task score: -(mean actions to reach 50 fixed goals 7 m apart);
//               container score: cells of a 50 x 50 grid over [-2.2, 2.2]^2 holding a final (x, y)
//   forward     solver: the 10 elites of largest x_T; task score max x_T; container mean x_T
//   halfroll    solver: the 10 elites with pitch closest to -pi/2; task score
//               -min |pitch + pi/2|; container score -mean |pitch + pi/2|
#pragma once

#include <memory>
#include <vector>

#include "qd/task_solver.h"
#include "tasks/hexapod/features.h"
#include "tasks/hexapod/qd_tasks.h"

namespace ruda {

class DownstreamTask : public TaskSolver {
 public:
  virtual double task_score(const Archive& archive) const = 0;
  virtual double container_score(const Archive& archive) const = 0;
};

// forward and halfroll: the `count` best elites by a per-elite score (higher is better)
class RankingTask : public DownstreamTask {
 public:
  RankingTask(std::function<double(const Individual&)> score, int count)
      : score_(std::move(score)), count_(count) {}
  std::vector<std::size_t> solve(const Archive& archive, Rng& rng) const override;
  double task_score(const Archive& archive) const override;       // the best score
  double container_score(const Archive& archive) const override;  // the mean score

 private:
  std::function<double(const Individual&)> score_;
  int count_;
};

struct NavigationConfig {
  double solver_goal_distance = 5.0;  // m, the solver's random goal
  double goal_spacing = 7.0;          // m, between the task score's fixed goals
  int goals = 50;
  double tolerance = 0.05;       // m, a goal is reached within this distance
  int max_actions = 100;         // per goal; a goal not reached by then costs max_actions
  int grid_cells = 50;           // per side, for the container score
  double grid_half_width = 2.2;  // m
};

// the container score's cell of a final position (x, y): i * grid_cells + j on the grid of
// config's grid_cells per side over [-grid_half_width, grid_half_width]^2; -1 outside it
int navigation_grid_cell(double x, double y, const NavigationConfig& config = {});

// where a sequence of actions leaves the robot, and what it took
struct NavigationOutcome {
  std::vector<std::size_t> actions;  // slots used, in order
  bool reached = false;
  double final_distance = 0;
  double x = 0, y = 0, yaw = 0;  // the robot's pose at the end
};

// the robot's pose after applying displacement d from pose (x, y, yaw)
Displacement compose(const Displacement& pose, const Displacement& d);

class NavigationTask : public DownstreamTask {
 public:
  explicit NavigationTask(NavigationConfig config = {}) : config_(config) {}
  std::vector<std::size_t> solve(const Archive& archive, Rng& rng) const override;
  double task_score(const Archive& archive) const override;
  double container_score(const Archive& archive) const override;

  // greedy navigation from `start` to (gx, gy): each action is the elite whose displacement
  // brings the robot closest to the goal; stops within tolerance, after max_actions, or when no
  // elite gets closer (failure)
  NavigationOutcome navigate(const Archive& archive, Displacement start, double gx,
                             double gy) const;
  // the task score's goals: goal k + 1 lies goal_spacing from goal k (the first from the origin)
  // at heading k times the golden angle (2.39996 rad)
  std::vector<std::pair<double, double>> fixed_goals() const;
  const NavigationConfig& config() const { return config_; }

 private:
  NavigationConfig config_;
};

std::unique_ptr<DownstreamTask> make_downstream_task(TaskKind task);

// how well one elite does the task by itself, higher better: forward x_T and halfroll
// -|pitch_T + pi/2| (the ranking solvers' scores); navigation, which composes elites, the
// distance the elite travels
double elite_task_score(TaskKind task, const Individual& elite);

}  // namespace ruda
