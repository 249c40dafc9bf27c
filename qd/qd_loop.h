// The generational QD loop shared by every variant (AURORA's, with pluggable descriptors):
//
//   select -> mutate -> evaluate (Scorer) -> describe -> add -> encoder update when due
//          -> container size control (threshold step, periodic refill)
//          -> (RUDA) task solver into the relevance buffer when due
//
// Iteration 0 evaluates `initial_batches` batches of random genomes; a learned descriptor
// source learns from them first (its update at iteration 0), and l starts from the bounding-box
// rule (container_size_control.h). Before the offspring are described the source is fitted to
// the container they enter (a normalised source's statistics, descriptor_normalisation.h; the
// buffer re-described with them); before every refill, to the container itself, so a refill
// re-describes every elite against the same statistics. After an encoder update every elite is
// described anew and the archive refilled; with raw latents (no normalisation), l is first
// rescaled by the change of the bounding-box rule between the old and the new descriptors (the
// latent scale changes, the density size control has found should not). With relevance, the
// threshold is multiplied by the ratio of the metric's median stretch over the iteration's
// offspring after and before each buffer update. Refills re-add at l (1 - epsilon), as the
// lab's code. Every random draw comes from one generator seeded once, in an order that does not
// depend on threads.
#pragma once

#include <chrono>
#include <functional>

#include "qd/archive.h"
#include "qd/container_size_control.h"
#include "qd/descriptor_source.h"
#include "qd/relevance.h"
#include "qd/rng.h"
#include "qd/scorer.h"
#include "qd/task_solver.h"
#include "qd/variation.h"

namespace ruda {

struct LoopConfig {
  int batch_size = 128;         // offspring per iteration
  int initial_batches = 2;      // random batches at iteration 0
  std::size_t genome_size = 0;  // genes of a genome: the task's (the hexapod's kGenomeSize)
  int encoder_first_gap = 10;   // encoder updates at 0, 10, 30, 60, ...
  // l rescaled by the bounding-box rule's change at encoder updates: raw latents change scale
  // at every update; z-scored ones do not, and the runs do not need it (docs/qd-core.md)
  bool rescale_threshold_at_encoder_update = true;
  ArchiveConfig archive;
  SizeControlConfig size_control;
  MutationConfig mutation;
  std::uint64_t seed = 0;
};

// what one iteration did; NaN where nothing was measured
struct IterationStats {
  int iteration = 0;
  std::size_t archive_size = 0;
  double threshold = 0;
  int evaluated = 0, invalid = 0, added = 0, replaced = 0, rejected = 0;
  double offspring_novelty_mean = 0, offspring_novelty_max = 0;  // before insertion
  double fitness_mean = kNoFitness, fitness_max = kNoFitness;    // over the archive
  bool encoder_updated = false, refilled = false;
  std::size_t lost_at_refill = 0;  // elites this iteration's refills dropped
  int relevant = -1;               // individuals the task solver pushed to the buffer (-1: not run)
  TrainingReport training;         // when encoder_updated
  double seconds = 0;              // the whole iteration
  double evaluation_seconds = 0, archive_seconds = 0, encoder_seconds = 0;
  double evals_per_s = 0;
};

// the task solver's schedule (RUDA, R-MeS): every `period` iterations from iteration `period` on
inline bool task_solver_due(int iteration, int period) {
  return iteration > 0 && iteration % period == 0;
}

// how often each periodic mechanism runs in a run of `iterations` iterations: encoder updates
// (a learned source), task-solver calls (with relevance, every task_period) and refills
struct ScheduleCounts {
  int encoder_updates = 0, solver_calls = 0, refills = 0;
};
ScheduleCounts schedule_counts(const LoopConfig& config, int task_period, int iterations);

class QdLoop {
 public:
  // scorer, source and metric must outlive the loop
  QdLoop(LoopConfig config, Scorer& scorer, DescriptorSource& source, const Metric& metric);

  // runs the next iteration (the first call is iteration 0) and returns its statistics
  IterationStats step();

  int next_iteration() const { return iteration_; }
  const Archive& archive() const { return archive_; }
  Archive& archive() { return archive_; }
  const LoopConfig& config() const { return config_; }
  Rng& rng() { return rng_; }
  long evaluations() const { return evaluations_; }
  long invalid_evaluations() const { return invalid_; }

  // replaces the metric; takes effect at the next insertion
  void set_metric(const Metric& metric) { archive_.set_metric(&metric); }

  // RUDA: every `period` iterations (10, 20, ...) the solver's elites enter the buffer, whose
  // descriptors are recomputed after every encoder update; the archive's metric should be a
  // RelevanceMetric over the same buffer. solver and buffer must outlive the loop
  void use_relevance(const TaskSolver& solver, RelevanceBuffer& buffer, int period) {
    solver_ = &solver;
    buffer_ = &buffer;
    task_period_ = period;
  }
  bool uses_relevance() const { return solver_ != nullptr; }

  // for checkpoints: the loop's own counters, restored as they were
  struct Counters {
    int iteration = 0;
    long evaluations = 0, invalid = 0;
    std::int64_t next_id = 0;
  };
  Counters counters() const { return {iteration_, evaluations_, invalid_, next_id_}; }
  void restore(const Counters& c) {
    iteration_ = c.iteration;
    evaluations_ = c.evaluations;
    invalid_ = c.invalid;
    next_id_ = c.next_id;
  }

  // describes every elite anew and refills the archive with them; returns how many were lost
  std::size_t redescribe_and_refill();

 private:
  std::vector<Genome> offspring();
  // evaluates genomes; valid individuals in index order, counts in stats
  std::vector<Individual> evaluate(const std::vector<Genome>& genomes, IterationStats& stats);
  void insert(std::vector<Individual> individuals, IterationStats& stats);
  std::vector<const Individual*> elite_pointers() const;
  // the elites' descriptors after the source is fitted to them; the buffer re-described when the
  // source's descriptors changed (a refit, or source_learned)
  RowMatrix describe_container(bool source_learned);
  // refills the archive with descriptors; returns how many elites it lost
  std::size_t refill(RowMatrix descriptors);
  // the median of the metric's stretch at points (1 when there are none)
  double typical_stretch(const RowMatrix& points) const;

  LoopConfig config_;
  Scorer& scorer_;
  DescriptorSource& source_;
  Rng rng_;
  Archive archive_;
  int iteration_ = 0;
  long evaluations_ = 0, invalid_ = 0;
  std::int64_t next_id_ = 0;
  const TaskSolver* solver_ = nullptr;
  RelevanceBuffer* buffer_ = nullptr;
  int task_period_ = 10;
};

}  // namespace ruda
