// The QD core's costs at the paper's archive size, measured on real hexapod evaluations, and
// their projected share of a full run.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>

namespace ruda {

struct QdBenchmarkReport {
  int archive_size = 0;  // N, elites in the measured archive
  int offspring = 128;   // batch inserted
  int threads = 0;
  double evals_per_s = 0;  // simulation, measured while collecting the observations
  // median time to refit the descriptor normalisation to the N elites (encoding them all)
  double normalisation_fit_s = 0;
  // median time to insert `offspring` individuals (refit + describe + add)
  double insert_batch_s = 0;
  double refill_s = 0;          // median time to refit, then empty and re-add all N elites
  double first_training_s = 0;  // auto-encoder training from scratch on N observations
  int first_training_epochs = 0;
  double update_training_s = 0;  // a later update, weights carried over, plus re-encoding N
  int update_training_epochs = 0;
  // projection for a run of `iterations` iterations (15 000 in the paper)
  int iterations = 15000;
  int encoder_updates = 0;  // updates at 0, 10, 30, ... within the run
  double simulation_share = 0, archive_share = 0, encoder_share = 0;
  double projected_run_s = 0;
};

// evaluates `archive_size` + `offspring` random controllers on m, trains the auto-encoder on
// them, fills an archive and times insertion, refill and training; progress gets 0..1
QdBenchmarkReport run_qd_benchmark(const mjModel* m, int threads, int archive_size,
                                   std::uint64_t seed,
                                   const std::function<void(double)>& progress = {});

}  // namespace ruda
