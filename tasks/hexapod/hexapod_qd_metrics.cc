#include "tasks/hexapod/hexapod_qd_metrics.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/episode.h"
#include "tasks/hexapod/features.h"

namespace ruda {

double qd_fitness(TaskKind task, const Individual& e) {
  // the same arithmetic as make_qd_task's fitness, on the features the scorer recorded
  switch (task) {
    case TaskKind::kNavigation: {
      const Displacement d = displacement(e);
      return circular_orientation_fitness(d.x, d.y, d.yaw);
    }
    case TaskKind::kForward:
      return final_x(e);
    case TaskKind::kHalfRoll:
      return -std::abs(final_pitch(e) + std::numbers::pi / 2);
  }
  throw std::invalid_argument("unknown task");
}

double qd_score_offset(TaskKind task) {
  if (task == TaskKind::kForward) return -kMaxHorizontalTravel;
  return task == TaskKind::kHalfRoll ? -1.5 * std::numbers::pi : -std::numbers::pi;
}

std::string qd_fitness_description(TaskKind task) {
  const std::string what =
      task == TaskKind::kNavigation
          ? "-|wrap(yaw_T - beta)| (rad), the orientation error of a circular trajectory to the "
            "final (x, y)"
      : task == TaskKind::kForward ? "x_T (m), the torso's final x"
                                   : "-|pitch_T + pi/2| (rad)";
  return "the task's QD fitness " + what +
         ", computed from each elite's recorded pose for every variant (the archive's own "
         "fitness for aurora, mes and hc; measured alike on ruda's and rmes's, which optimise "
         "none)";
}

std::string qd_offset_description(TaskKind task) {
  return task == TaskKind::kForward
             ? "the fitness's lower bound: a valid episode's torso ends within 10 m of its start "
               "at the origin (engine/episode.h kMaxHorizontalTravel)"
             : "the fitness's lower bound: an angle error is at most pi";
}

ArchiveQdMetrics archive_qd_metrics(TaskKind task, const std::vector<Individual>& elites) {
  std::vector<long> duty_factor(elites.size()), body_orientation(elites.size());
  std::vector<double> fitness(elites.size());
  for (std::size_t i = 0; i < elites.size(); ++i) {
    duty_factor[i] = grid_cell(space_coordinates(HandCodedSpace::kDutyFactor, elites[i]));
    body_orientation[i] = grid_cell(space_coordinates(HandCodedSpace::kBodyOrientation, elites[i]));
    fitness[i] = qd_fitness(task, elites[i]);
  }
  const double offset = qd_score_offset(task);
  return {grid_qd_metrics(duty_factor, fitness, kGridCells, offset),
          grid_qd_metrics(body_orientation, fitness, kGridCells, offset)};
}

std::array<double, 6> qd_metric_values(const ArchiveQdMetrics& m) {
  return {m.duty_factor.qd_score,      m.duty_factor.coverage,    m.body_orientation.qd_score,
          m.body_orientation.coverage, m.duty_factor.max_fitness, m.duty_factor.mean_fitness};
}

}  // namespace ruda
