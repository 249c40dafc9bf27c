// The QD core's costs at the paper's archive size, measured on real hexapod evaluations, and
// their projected share of a full run.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "qd/variants.h"

namespace ruda {

// one archive pipeline's costs (medians of 5)
struct ArchiveCosts {
  // refit the descriptor normalisation to the N elites (their latents z-scored anew)
  double normalisation_fit_s = 0;
  // insert `offspring` fresh individuals: refit, (with relevance) re-describe the buffer,
  // encode the offspring, add them
  double insert_batch_s = 0;
  double refill_s = 0;  // refit, then empty and re-add all N elites
};

struct QdBenchmarkReport {
  int archive_size = 0;                             // N, elites in the measured archive
  int offspring = VariantConfig{}.loop.batch_size;  // batch inserted, the paper's
  int buffer_size = VariantConfig{}.buffer_size;    // relevance buffer members (RUDA's)
  int threads = 0;
  double evals_per_s = 0;       // simulation, measured while collecting the observations
  ArchiveCosts euclidean;       // AURORA's pipeline (MeS: the same archive)
  ArchiveCosts relevance;       // RUDA's: distances stretched by relevance to the buffer
  double first_training_s = 0;  // auto-encoder training from scratch on N observations
  int first_training_epochs = 0;
  double update_training_s = 0;  // a later update, weights carried over, plus re-encoding N
  int update_training_epochs = 0;
  // projection for a RUDA run of `iterations` iterations (15 000 in the paper): the costlier
  // archive (relevance) and the encoder
  int iterations = 15000;
  int encoder_updates = 0;  // updates at 0, 10, 30, ... within the run
  double simulation_share = 0, archive_share = 0, encoder_share = 0;
  double projected_run_s = 0;
  double simulation_s = 0, archive_s = 0, encoder_s = 0;  // the projected run's parts
};

// the projected wall time of one RUDA run and of the paper's protocol on `cores` worker cores,
// from a report's measured costs. One core evaluates at the measured rate per thread; an
// iteration's batch of equal-length episodes runs in ceil(batch / c) rounds on c cores (so one
// run uses at most `offspring` cores); the archive and the encoder are serial, as measured here.
// The protocol's runs share the cores: the split (runs at once, cores each) with the shortest
// wall time is chosen
struct ScalingRow {
  int cores = 0;
  double run_s = 0;         // one run on min(cores, offspring) cores
  double serial_share = 0;  // of that run: archive + encoder
  double protocol_s = 0;    // `protocol_runs` runs
  int runs_at_once = 0, cores_per_run = 0;
};
std::vector<ScalingRow> project_scaling(const QdBenchmarkReport& report,
                                        const std::vector<int>& cores, int protocol_runs = 150);

// `ruda bench --qd --json`'s objects (the scaling rows are added beside the report)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ArchiveCosts, normalisation_fit_s, insert_batch_s, refill_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(QdBenchmarkReport, archive_size, offspring, buffer_size, threads,
                                   evals_per_s, euclidean, relevance, first_training_s,
                                   first_training_epochs, update_training_s, update_training_epochs,
                                   iterations, encoder_updates, projected_run_s, simulation_s,
                                   archive_s, encoder_s, simulation_share, archive_share,
                                   encoder_share)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ScalingRow, cores, run_s, serial_share, protocol_s, runs_at_once,
                                   cores_per_run)

// evaluates `archive_size` + `offspring` random controllers on m, trains the auto-encoder on
// them, fills an archive and times insertion, refill and training; progress gets 0..1
QdBenchmarkReport run_qd_benchmark(const mjModel* m, int threads, int archive_size,
                                   std::uint64_t seed,
                                   const std::function<void(double)>& progress = {});

}  // namespace ruda
