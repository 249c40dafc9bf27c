#include "tasks/hexapod/qd_tasks.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/orientation.h"
#include "engine/util/enum_names.h"

namespace ruda {

namespace {

const EnumNames<TaskKind, 3> kTaskNames = {{{TaskKind::kNavigation, "navigation"},
                                            {TaskKind::kForward, "forward"},
                                            {TaskKind::kHalfRoll, "halfroll"}}};

}  // namespace

TaskKind parse_task(const std::string& name) { return parse_enum(kTaskNames, name, "task"); }

const char* task_name(TaskKind task) { return enum_name(kTaskNames, task); }

std::vector<std::string> task_names() { return enum_name_list(kTaskNames); }

double circular_orientation_fitness(double x, double y, double yaw) {
  // the circle through the start, tangent to the start's heading, that passes through (x, y):
  // beta is the heading a robot following it has on arrival
  const double b = std::sqrt((x / 2) * (x / 2) + (y / 2) * (y / 2));
  const double alpha = std::atan2(y, x);
  const double a = b / std::cos(alpha);
  double beta = std::atan2(y, x - a);
  if (x < 0) beta -= std::numbers::pi;
  beta = wrap_angle(beta);
  return -std::abs(wrap_angle(yaw - beta));
}

QdTask make_qd_task(TaskKind task) {
  switch (task) {
    case TaskKind::kNavigation:
      return {task, 2,
              [](const EvaluationResult& r) {
                const Pose& p = r.final_pose_initial;
                return circular_orientation_fitness(p.x, p.y, p.yaw);
              },
              [](const EvaluationResult& r) {
                Eigen::VectorXd d(2);
                d << r.final_pose_initial.x, r.final_pose_initial.y;
                return d;
              },
              1500};
    case TaskKind::kForward:
      return {
          task, kLegs, [](const EvaluationResult& r) { return r.final_pose.x; },
          [](const EvaluationResult& r) {
            return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.duty_factor.data(), kLegs));
          },
          5000};
    case TaskKind::kHalfRoll:
      return {task, 2,
              [](const EvaluationResult& r) {
                return -std::abs(r.final_pose.pitch + std::numbers::pi / 2);
              },
              [](const EvaluationResult& r) {
                Eigen::VectorXd d(2);
                d << r.final_pose.yaw, r.final_pose.roll;
                return d;
              },
              5000};
  }
  throw std::invalid_argument("unknown task");
}

}  // namespace ruda
