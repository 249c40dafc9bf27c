#include "qd/qd_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// a learned source's first training, on the initial population
void learn_from_initial_population(DescriptorSource& source, const std::vector<Individual>& fresh,
                                   Rng& rng, IterationStats& stats) {
  auto te = Clock::now();
  stats.training = source.learn(pointers_to(fresh), rng);
  stats.encoder_updated = true;
  stats.encoder_seconds += since(te);
}

// the archive at the end of an iteration: its size, threshold and the fitness of the elites
// that have one
void record_archive_statistics(const Archive& archive, IterationStats& stats) {
  stats.archive_size = archive.size();
  stats.threshold = archive.threshold();
  double f_sum = 0, f_max = -std::numeric_limits<double>::infinity();
  int f_count = 0;
  for (const auto& e : archive.elites()) {
    if (std::isnan(e.fitness)) continue;
    f_sum += e.fitness;
    f_max = std::max(f_max, e.fitness);
    ++f_count;
  }
  if (f_count) {
    stats.fitness_mean = f_sum / f_count;
    stats.fitness_max = f_max;
  }
}

}  // namespace

QdLoop::QdLoop(LoopConfig config, Scorer& scorer, DescriptorSource& source, const Metric& metric)
    : config_(config),
      scorer_(scorer),
      source_(source),
      rng_(config.seed),
      archive_(config.archive, &metric, 0.0) {
  if (config_.genome_size == 0) throw std::invalid_argument("LoopConfig: genome_size must be set");
}

std::vector<const Individual*> QdLoop::elite_pointers() const {
  return pointers_to(archive_.elites());
}

std::vector<Genome> QdLoop::offspring() {
  std::vector<Genome> out;
  if (iteration_ == 0 || archive_.empty()) {
    const int n = (iteration_ == 0 ? config_.initial_batches : 1) * config_.batch_size;
    for (int i = 0; i < n; ++i) {
      out.push_back(uniform_genome(config_.genome_size, config_.mutation, rng_));
    }
    return out;
  }
  // parents first, then their mutations, in index order
  for (std::size_t slot : select_uniform(archive_.size(), config_.batch_size, rng_)) {
    out.push_back(archive_.elite(slot).genome);
  }
  for (Genome& g : out) polynomial_mutation(g, config_.mutation, rng_);
  return out;
}

std::vector<Individual> QdLoop::evaluate(const std::vector<Genome>& genomes,
                                         IterationStats& stats) {
  auto t0 = Clock::now();
  scorer_.submit(genomes);
  std::vector<Scored> slots(genomes.size());
  Scored s;
  while (scorer_.next(s)) slots[s.index] = std::move(s);
  std::vector<Individual> valid;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i].valid) {
      ++stats.invalid;
      continue;
    }
    Individual ind = std::move(slots[i].individual);
    ind.genome = genomes[i];
    ind.id = next_id_ + static_cast<std::int64_t>(i);
    valid.push_back(std::move(ind));
  }
  next_id_ += static_cast<std::int64_t>(genomes.size());
  stats.evaluated = static_cast<int>(genomes.size());
  evaluations_ += stats.evaluated;
  invalid_ += stats.invalid;
  stats.evaluation_seconds = since(t0);
  stats.evals_per_s = stats.evaluated / std::max(stats.evaluation_seconds, 1e-9);
  return valid;
}

void QdLoop::insert(std::vector<Individual> individuals, IterationStats& stats) {
  if (individuals.empty()) return;
  // described against the container they enter (against themselves when it is empty); the
  // buffer follows the source's every change
  if (source_.fit_to_container(archive_.empty() ? pointers_to(individuals) : elite_pointers()) &&
      buffer_) {
    buffer_->redescribe(source_);
  }
  RowMatrix descriptors = source_.describe(pointers_to(individuals));
  if (archive_.empty()) {
    archive_.set_threshold(initial_threshold(descriptors, config_.size_control.target));
  }
  double nov_sum = 0, nov_max = 0;
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    const Eigen::VectorXd d = descriptors.row(static_cast<Eigen::Index>(i)).transpose();
    double nov = 0;
    const AddStatus status = archive_.add(std::move(individuals[i]), d, &nov);
    nov_sum += nov;
    nov_max = std::max(nov_max, nov);
    switch (status) {
      case AddStatus::kAdded:
        ++stats.added;
        break;
      case AddStatus::kReplaced:
        ++stats.replaced;
        break;
      case AddStatus::kRejected:
        ++stats.rejected;
        break;
    }
  }
  stats.offspring_novelty_mean = nov_sum / static_cast<double>(individuals.size());
  stats.offspring_novelty_max = nov_max;
}

double QdLoop::typical_stretch(const RowMatrix& points) const {
  if (points.rows() == 0) return 1.0;
  std::vector<double> stretch(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    stretch[static_cast<std::size_t>(i)] = archive_.metric().stretch(points.row(i).transpose());
  }
  auto mid = stretch.begin() + static_cast<std::ptrdiff_t>(stretch.size() / 2);
  std::nth_element(stretch.begin(), mid, stretch.end());
  return *mid;
}

RowMatrix QdLoop::describe_container(bool source_learned) {
  RowMatrix described;
  if ((source_.fit_to_container(elite_pointers(), &described) || source_learned) && buffer_) {
    buffer_->redescribe(source_);
  }
  return described;
}

std::size_t QdLoop::refill(RowMatrix descriptors) {
  // the lab's refill (update_container in AURORA's modifiers) re-adds at l (1 - epsilon), so
  // elites a little nearer than l, which the add rule let in as replacements, stay
  const double l = archive_.threshold();
  const std::size_t before = archive_.size();
  archive_.set_threshold(l * (1 - config_.archive.epsilon));
  const std::size_t kept = archive_.refill(std::move(descriptors));
  archive_.set_threshold(l);
  return before - kept;
}

std::size_t QdLoop::redescribe_and_refill() {
  if (archive_.empty()) return 0;
  return refill(describe_container(false));
}

IterationStats QdLoop::step() {
  auto t0 = Clock::now();
  IterationStats stats;
  stats.iteration = iteration_;

  // variation and evaluation
  std::vector<Individual> fresh = evaluate(offspring(), stats);
  // RUDA: this iteration's offspring, to measure how the buffer update moves the metric's scale
  const bool solver_due = solver_ && task_solver_due(iteration_, task_period_);
  const std::vector<Individual> probe = solver_due ? fresh : std::vector<Individual>{};

  // a learned source learns from the initial population before it can describe anything
  const bool update_due =
      source_.learns() && encoder_update_due(iteration_, config_.encoder_first_gap);
  if (update_due && !source_.ready() && fresh.size() >= 2) {
    learn_from_initial_population(source_, fresh, rng_, stats);
  }

  // insertion
  auto ta = Clock::now();
  if (source_.ready()) insert(std::move(fresh), stats);
  stats.archive_seconds += since(ta);

  // encoder update on the archive: new descriptors, a new scale, a refill
  if (update_due && !stats.encoder_updated && archive_.size() >= 2) {
    auto te = Clock::now();
    const double old_scale = initial_threshold(archive_.descriptors(), config_.size_control.target);
    stats.training = source_.learn(elite_pointers(), rng_);
    stats.encoder_updated = true;
    RowMatrix descriptors = describe_container(true);
    // keep the density size control has found, in the new descriptors' scale
    if (config_.rescale_threshold_at_encoder_update) {
      const double new_scale = initial_threshold(descriptors, config_.size_control.target);
      archive_.set_threshold(archive_.threshold() * new_scale / old_scale);
    }
    stats.lost_at_refill += refill(std::move(descriptors));
    stats.refilled = true;
    stats.encoder_seconds += since(te);
  }

  // container size control
  ta = Clock::now();
  archive_.set_threshold(
      next_threshold(archive_.threshold(), archive_.size(), config_.size_control));
  if (refill_due(iteration_, config_.size_control) && !archive_.empty()) {
    stats.lost_at_refill += redescribe_and_refill();
    stats.refilled = true;
  }
  stats.archive_seconds += since(ta);

  // RUDA: the elites the task solver used become relevant
  if (solver_due && !archive_.empty()) {
    ta = Clock::now();
    const std::vector<std::size_t> used = solver_->solve(archive_, rng_);
    // the metric's scale moves with the buffer: keep the density size control has found, for
    // the points the threshold decides on, the offspring (described as the archive is now).
    // the median: an elite the solver keeps choosing ("with replacement") comes to sit on k
    // copies of itself and its relevance to 1e12; over the elites, a mean made the threshold
    // jump x8e11 in one step and a median, once the elites were mostly such, kept raising it
    // until nothing could enter (both measured: the archive down to one elite)
    const RowMatrix points =
        probe.empty() ? RowMatrix(archive_.descriptors()) : source_.describe(pointers_to(probe));
    const double before = typical_stretch(points);
    for (std::size_t slot : used) {
      buffer_->push(archive_.elite(slot), archive_.descriptors().row(slot).transpose());
    }
    archive_.set_threshold(archive_.threshold() * typical_stretch(points) / before);
    stats.relevant = static_cast<int>(used.size());
    stats.archive_seconds += since(ta);
  }

  record_archive_statistics(archive_, stats);
  stats.seconds = since(t0);
  ++iteration_;
  return stats;
}

ScheduleCounts schedule_counts(const LoopConfig& config, int task_period, int iterations) {
  ScheduleCounts n;
  for (int it = 0; it < iterations; ++it) {
    n.encoder_updates += encoder_update_due(it, config.encoder_first_gap);
    n.solver_calls += task_solver_due(it, task_period);
    n.refills += refill_due(it, config.size_control);
  }
  return n;
}

}  // namespace ruda
