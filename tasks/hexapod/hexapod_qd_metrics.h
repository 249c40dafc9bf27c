// The standard QD metrics (qd/qd_metrics.h) of a hexapod archive, defined alike for every
// variant so that runs compare:
//
//   fitness  the task's QD fitness (qd_tasks.h) computed from each elite's recorded features:
//            navigation -|wrap(yaw_T - beta)| (rad), forward x_T (m), halfroll
//            -|pitch_T + pi/2| (rad). AURORA, MES and HC optimise it, and for their elites it
//            is the archive's own fitness, bit for bit; RUDA and R-MeS have no QD fitness, and
//            the same function is measured on theirs
//   offset   the fitness's lower bound: -pi for navigation (an angle error of at most pi),
//            -3 pi / 2 for halfroll (the paper's pitch lies in [-pi, pi], orientation.h);
//            -10 m for forward (a valid episode's torso ends within kMaxHorizontalTravel = 10 m
//            of its start at the origin)
//   grids    the Duty-Factor and the Body-Orientation spaces (hand_coded_grids.h), 5^6 = 15 625
//            cells each, the grids of the paper's Fig. 6
#pragma once

#include <array>
#include <string>
#include <vector>

#include "qd/qd_metrics.h"
#include "qd/types.h"
#include "tasks/hexapod/hand_coded_grids.h"
#include "tasks/hexapod/qd_tasks.h"

namespace ruda {

// the task's QD fitness of an elite, from its features (higher is better)
double qd_fitness(TaskKind task, const Individual& elite);

// the offset subtracted from every fitness in the QD-score: the fitness's lower bound
double qd_score_offset(TaskKind task);

// what qd_fitness is for the task and where the offset comes from, in words, for summary.json
std::string qd_fitness_description(TaskKind task);
std::string qd_offset_description(TaskKind task);

// the metrics of an archive on each hand-coded grid (max and mean fitness agree on both)
struct ArchiveQdMetrics {
  QdMetrics duty_factor, body_orientation;
  const QdMetrics& on(HandCodedSpace space) const {
    return space == HandCodedSpace::kDutyFactor ? duty_factor : body_orientation;
  }
};
ArchiveQdMetrics archive_qd_metrics(TaskKind task, const std::vector<Individual>& elites);

// the columns progress.csv carries them in (coverage in %, as ruda analyze's final.csv) and
// their values in that order
inline constexpr std::array<const char*, 6> kQdMetricColumns = {
    "qd_score_duty_factor",      "coverage_duty_factor", "qd_score_body_orientation",
    "coverage_body_orientation", "max_fitness",          "mean_fitness"};
std::array<double, 6> qd_metric_values(const ArchiveQdMetrics& m);

}  // namespace ruda
