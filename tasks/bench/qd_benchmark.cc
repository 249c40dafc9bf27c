#include "tasks/bench/qd_benchmark.h"

#include <chrono>
#include <limits>

#include "engine/batch_evaluator.h"
#include "engine/bench/throughput.h"
#include "engine/random_genomes.h"
#include "engine/util/quantiles.h"
#include "qd/archive.h"
#include "qd/container_size_control.h"
#include "qd/variants.h"
#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<const Individual*> pointers(const std::vector<Individual>& v, std::size_t begin,
                                        std::size_t end) {
  std::vector<const Individual*> out;
  for (std::size_t i = begin; i < end; ++i) out.push_back(&v[i]);
  return out;
}

void report(const std::function<void(double)>& progress, double f) {
  if (progress) progress(f);
}

// observations of real controllers: total random genomes evaluated, in batches of 512
std::vector<Individual> evaluate_random_controllers(BatchEvaluator& evaluator, std::size_t total,
                                                    std::uint64_t seed,
                                                    const std::function<void(double)>& progress) {
  std::vector<Individual> individuals;
  for (std::size_t done = 0; done < total;) {
    const std::size_t n = std::min<std::size_t>(512, total - done);
    std::vector<Genome> genomes;
    for (std::size_t i = 0; i < n; ++i) genomes.push_back(random_genome(seed, done + i));
    for (const auto& r : evaluator.evaluate(genomes)) {
      individuals.push_back(individual_from_result(r, {}, {}));
      individuals.back().genome = genomes[r.index];
    }
    done += n;
    report(progress, 0.5 * done / total);
  }
  return individuals;
}

// the encoder: a first training from scratch, then an update with weights carried over, timed
// into rep; returns the elites' descriptors after the update
RowMatrix time_encoder(DescriptorSource& source, const std::vector<const Individual*>& elites,
                       Rng& rng, QdBenchmarkReport& rep,
                       const std::function<void(double)>& progress) {
  TrainingReport first = source.learn(elites, rng);
  rep.first_training_s = first.seconds;
  rep.first_training_epochs = first.epochs;
  report(progress, 0.7);
  auto t0 = Clock::now();
  TrainingReport update = source.learn(elites, rng);
  RowMatrix descriptors;
  source.fit_to_container(elites, &descriptors);
  rep.update_training_s = since(t0);
  rep.update_training_epochs = update.epochs;
  report(progress, 0.9);
  return descriptors;
}

// the offspring as a run meets them: never described by the current encoder
std::vector<Individual> fresh_copies(const std::vector<Individual>& individuals, std::size_t begin,
                                     std::size_t end) {
  std::vector<Individual> out(individuals.begin() + static_cast<std::ptrdiff_t>(begin),
                              individuals.begin() + static_cast<std::ptrdiff_t>(end));
  for (Individual& i : out) i.cached_latent_revision = 0;
  return out;
}

// the median distance from an elite to its nearest, under metric, over every 10th elite
double median_nearest_distance(const Archive& archive, const Metric& metric) {
  std::vector<double> nearest;
  for (Eigen::Index i = 0; i < archive.descriptors().rows(); i += 10) {
    Eigen::VectorXd d;
    metric.distances_from(archive.descriptors().row(i).transpose(), archive.descriptors(), d);
    d[i] = std::numeric_limits<double>::infinity();
    nearest.push_back(d.minCoeff());
  }
  return median(nearest);
}

// an archive of N elites under metric (threshold 0 adds them all); insertion at the median
// distance between nearest elites, so offspring take every branch of the add rule; the refill
// at threshold 0, which keeps all N and makes every re-insertion a full distance pass: an upper
// bound. With a buffer, the insertion re-describes it as the loop does after every refit
ArchiveCosts time_archive(DescriptorSource& source, const std::vector<Individual>& individuals,
                          const RowMatrix& descriptors, const Metric& metric,
                          RelevanceBuffer* buffer, const QdBenchmarkReport& rep) {
  Archive full({0.1, 15}, &metric, 0.0);
  for (int i = 0; i < rep.archive_size; ++i) {
    full.add(individuals[i], descriptors.row(i).transpose());
  }
  const double insert_threshold = median_nearest_distance(full, metric);
  std::vector<double> insert_times, refill_times, fit_times;
  for (int rep_i = 0; rep_i < 5; ++rep_i) {
    Archive a = full;
    a.set_threshold(insert_threshold);
    std::vector<Individual> offspring =
        fresh_copies(individuals, rep.archive_size, rep.archive_size + rep.offspring);
    auto tf = Clock::now();
    source.fit_to_container(pointers_to(a.elites()));  // the container's statistics
    fit_times.push_back(since(tf));
    auto ti = Clock::now();
    if (buffer) buffer->redescribe(source);
    RowMatrix d = source.describe(pointers_to(offspring));
    for (int i = 0; i < rep.offspring; ++i) {
      double novelty = 0;
      a.add(std::move(offspring[i]), d.row(i).transpose(), &novelty);
    }
    insert_times.push_back(since(ti));
    Archive b = full;
    auto tr = Clock::now();
    b.refill(b.descriptors());
    refill_times.push_back(since(tr));
  }
  ArchiveCosts costs;
  costs.normalisation_fit_s = median(fit_times);
  costs.insert_batch_s = median(insert_times) + costs.normalisation_fit_s;
  costs.refill_s = median(refill_times) + costs.normalisation_fit_s;
  return costs;
}

// both pipelines on RUDA's source: Euclidean (AURORA's metric) and RUDA's relevance to its
// buffer, filled with every (N / buffer)-th elite
void time_archives(VariantParts& ruda, const std::vector<Individual>& individuals,
                   const RowMatrix& descriptors, QdBenchmarkReport& rep) {
  EuclideanMetric euclid;
  rep.euclidean = time_archive(*ruda.source, individuals, descriptors, euclid, nullptr, rep);
  RelevanceBuffer& buffer = *ruda.buffer;
  const int stride = std::max(1, rep.archive_size / rep.buffer_size);
  for (int i = 0; i < rep.archive_size && buffer.size() < buffer.capacity(); i += stride) {
    buffer.push(individuals[i], descriptors.row(i).transpose());
  }
  rep.relevance = time_archive(*ruda.source, individuals, descriptors, *ruda.metric, &buffer, rep);
}

// projection of a RUDA run: per iteration, simulation + insertion + a refill every 10, with
// relevance; the encoder's updates at 0, 10, 30, ...
void project_run(QdBenchmarkReport& rep) {
  const VariantConfig ruda;
  rep.encoder_updates =
      schedule_counts(ruda.loop, ruda.task_period, rep.iterations).encoder_updates;
  rep.simulation_s = rep.iterations * rep.offspring / rep.evals_per_s;
  rep.archive_s = rep.iterations * (rep.relevance.insert_batch_s + rep.relevance.refill_s / 10);
  rep.encoder_s = rep.encoder_updates * rep.update_training_s;
  rep.projected_run_s = rep.simulation_s + rep.archive_s + rep.encoder_s;
  rep.simulation_share = rep.simulation_s / rep.projected_run_s;
  rep.archive_share = rep.archive_s / rep.projected_run_s;
  rep.encoder_share = rep.encoder_s / rep.projected_run_s;
}

}  // namespace

std::vector<ScalingRow> project_scaling(const QdBenchmarkReport& rep, const std::vector<int>& cores,
                                        int protocol_runs) {
  const double eval_s = rep.threads / rep.evals_per_s;  // one evaluation on one core
  const double serial_per_iteration = rep.archive_s / rep.iterations;
  auto run_s = [&](int c) {
    const int rounds = (rep.offspring + c - 1) / c;
    return rep.iterations * (rounds * eval_s + serial_per_iteration) + rep.encoder_s;
  };
  std::vector<ScalingRow> rows;
  for (int total : cores) {
    ScalingRow row;
    row.cores = total;
    const int c_run = std::min(total, rep.offspring);
    row.run_s = run_s(c_run);
    row.serial_share = (rep.archive_s + rep.encoder_s) / row.run_s;
    row.protocol_s = std::numeric_limits<double>::infinity();
    for (int c = 1; c <= c_run; ++c) {
      const int at_once = std::min(protocol_runs, total / c);
      const int waves = (protocol_runs + at_once - 1) / at_once;
      const double wall = waves * run_s(c);
      if (wall < row.protocol_s) {
        row.protocol_s = wall;
        row.runs_at_once = at_once;
        row.cores_per_run = c;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

QdBenchmarkReport run_qd_benchmark(const mjModel* m, int threads, int archive_size,
                                   std::uint64_t seed,
                                   const std::function<void(double)>& progress) {
  QdBenchmarkReport rep;
  rep.archive_size = archive_size;

  BatchEvaluator evaluator(m, threads);
  rep.threads = evaluator.concurrency();
  const std::size_t total = archive_size + rep.offspring;
  auto t0 = Clock::now();
  const std::vector<Individual> individuals =
      evaluate_random_controllers(evaluator, total, seed, progress);
  rep.evals_per_s = total / since(t0);

  // a RUDA run's parts with the paper's settings: latents z-scored over the container
  VariantConfig ruda;
  ruda.encoder.threads = threads;
  ruda.buffer_size = rep.buffer_size;
  Rng rng(seed);
  VariantParts parts = make_variant(ruda, rng);
  const RowMatrix descriptors =
      time_encoder(*parts.source, pointers(individuals, 0, archive_size), rng, rep, progress);
  time_archives(parts, individuals, descriptors, rep);
  project_run(rep);
  report(progress, 1.0);
  return rep;
}

}  // namespace ruda
