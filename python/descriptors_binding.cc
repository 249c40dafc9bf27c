// ruda.descriptors and ruda.task_scores: the hand-coded descriptors and the downstream tasks'
// scores of given results, computed by tasks/hexapod as a run computes them.
#include <pybind11/numpy.h>

#include <cstdint>
#include <limits>
#include <string>

#include "python/bindings.h"
#include "python/result_arrays.h"
#include "qd/archive.h"
#include "qd/distance_metric.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/hexapod/hand_coded_grids.h"
#include "tasks/hexapod/hexapod_scorer.h"
#include "tasks/hexapod/qd_tasks.h"

namespace py = pybind11;

namespace ruda::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr TaskKind kTasks[] = {TaskKind::kNavigation, TaskKind::kForward, TaskKind::kHalfRoll};

// an (N) int64 array of f(individual) for valid results, -1 for invalid ones
template <typename F>
py::array_t<std::int64_t> cells(const std::vector<EvaluationResult>& results,
                                const std::vector<Individual>& individuals, F f) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(results.size()));
  std::int64_t* out = a.mutable_data();
  for (std::size_t i = 0; i < results.size(); ++i) {
    out[i] = results[i].valid() ? f(individuals[i]) : -1;
  }
  return a;
}

py::dict descriptors(const py::object& mapping) {
  const std::vector<EvaluationResult> results = results_from_mapping(mapping);
  const auto n = static_cast<py::ssize_t>(results.size());
  std::vector<Individual> individuals;
  for (const auto& r : results) individuals.push_back(individual_from_result(r, {}, {}));

  py::dict d;
  for (HandCodedSpace space : {HandCodedSpace::kDutyFactor, HandCodedSpace::kBodyOrientation}) {
    d[(std::string(space_name(space)) + "_cell").c_str()] =
        cells(results, individuals,
              [space](const Individual& e) { return grid_cell(space_coordinates(space, e)); });
  }
  d["navigation_cell"] = cells(results, individuals, [](const Individual& e) {
    return navigation_grid_cell(final_x(e), final_y(e));
  });
  for (TaskKind kind : kTasks) {
    const QdTask task = make_qd_task(kind);
    py::array_t<double> descriptor({n, py::ssize_t{task.descriptor_dimension}});
    py::array_t<double> fitness(n), score(n);
    auto dv = descriptor.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const bool valid = results[i].valid();
      const Eigen::VectorXd x = task.descriptor(results[i]);
      for (int k = 0; k < task.descriptor_dimension; ++k) dv(i, k) = valid ? x[k] : kNaN;
      fitness.mutable_data()[i] = valid ? task.fitness(results[i]) : kNaN;
      score.mutable_data()[i] = valid ? elite_task_score(kind, individuals[i]) : kNaN;
    }
    const std::string name = task_name(kind);
    d[(name + "_descriptor").c_str()] = descriptor;
    d[(name + "_fitness").c_str()] = fitness;
    d[(name + "_score").c_str()] = score;
  }
  return d;
}

// the valid results as one container, as a run's final archive is scored (experiment.cc)
py::dict task_scores(const py::object& mapping) {
  const std::vector<EvaluationResult> results = results_from_mapping(mapping);
  std::vector<Individual> elites;
  for (const auto& r : results) {
    if (r.valid()) elites.push_back(individual_from_result(r, {}, {}));
  }
  EuclideanMetric metric;
  Archive archive(ArchiveConfig{}, &metric, 0.0);
  archive.restore(elites, RowMatrix::Zero(static_cast<Eigen::Index>(elites.size()), 1));
  py::dict d;
  for (TaskKind kind : kTasks) {
    const auto task = make_downstream_task(kind);
    py::dict scores;
    scores["task_score"] = task->task_score(archive);
    scores["container_score"] = task->container_score(archive);
    d[task_name(kind)] = scores;
  }
  d["elites"] = elites.size();
  return d;
}

}  // namespace

void bind_descriptors(py::module_& m) {
  m.def("descriptors", &descriptors, py::arg("results"),
        R"(The hand-coded descriptors and per-result task figures of results.

results: Engine.evaluate's dict, or load_run(path)['archive'] (final_pose,
final_pose_initial_frame or final_pose_initial, duty_factor, body_orientation; valid optional).
Returns a dict of numpy arrays, one row per result (NaN or -1 for invalid ones):
duty_factor_cell, body_orientation_cell (cells of the 5^6 grids, 0..15624), navigation_cell
(the 50 x 50 grid over [-2.2, 2.2]^2 of final (x, y), -1 outside), and for each task of
navigation, forward, halfroll: <task>_descriptor, <task>_fitness (the QD task's) and
<task>_score (how well the result does the downstream task alone).)");
  m.def("task_scores", &task_scores, py::arg("results"),
        R"(The downstream tasks' scores of the valid results taken as one container.

Returns {task: {'task_score': ..., 'container_score': ...}} for navigation, forward and halfroll,
and 'elites': how many valid results there were.)");
}

}  // namespace ruda::python
