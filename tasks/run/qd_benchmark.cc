#include "tasks/run/qd_benchmark.h"

#include <chrono>
#include <limits>

#include "engine/batch_evaluator.h"
#include "engine/bench/throughput.h"
#include "engine/random_genomes.h"
#include "engine/util/quantiles.h"
#include "qd/archive.h"
#include "qd/container_size_control.h"
#include "qd/descriptor_normalisation.h"
#include "qd/descriptor_source.h"
#include "qd/nn/conv_autoencoder.h"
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

// an archive of N elites (threshold 0 adds them all); insertion at the median distance between
// nearest elites, so offspring take every branch of the add rule; the refill at threshold 0,
// which keeps all N and makes every re-insertion a full distance pass: an upper bound
void time_archive(DescriptorSource& source, const std::vector<Individual>& individuals,
                  const RowMatrix& descriptors, QdBenchmarkReport& rep) {
  const int archive_size = rep.archive_size;
  EuclideanMetric euclid;
  Archive full({0.1, 15}, &euclid, 0.0);
  for (int i = 0; i < archive_size; ++i) full.add(individuals[i], descriptors.row(i).transpose());
  std::vector<double> nearest;
  for (int i = 0; i < archive_size; i += 10) {
    Eigen::VectorXd d;
    euclidean_distances(descriptors.row(i).transpose(), full.descriptors(), d);
    d[i] = std::numeric_limits<double>::infinity();
    nearest.push_back(d.minCoeff());
  }
  const double insert_threshold = median(nearest);
  const auto elites = pointers(individuals, 0, archive_size);
  const std::size_t total = archive_size + rep.offspring;
  const auto offspring = pointers(individuals, archive_size, total);
  std::vector<double> insert_times, refill_times, fit_times;
  for (int rep_i = 0; rep_i < 5; ++rep_i) {
    Archive a = full;
    a.set_threshold(insert_threshold);
    auto tf = Clock::now();
    source.fit_to_container(elites);  // the container's statistics, before every insertion
    fit_times.push_back(since(tf));
    auto ti = Clock::now();
    RowMatrix d = source.describe(offspring);
    for (int i = 0; i < rep.offspring; ++i) {
      a.add(*offspring[i], d.row(i).transpose());
    }
    insert_times.push_back(since(ti));
    Archive b = full;
    auto tr = Clock::now();
    b.refill(b.descriptors());
    refill_times.push_back(since(tr));
  }
  rep.normalisation_fit_s = median(fit_times);
  rep.insert_batch_s = median(insert_times) + rep.normalisation_fit_s;
  rep.refill_s = median(refill_times) + rep.normalisation_fit_s;
}

// projection: per iteration, simulation + insertion + a refill every 10 iterations; the
// encoder's updates at 0, 10, 30, ...
void project_run(QdBenchmarkReport& rep) {
  for (int it = 0; it < rep.iterations; ++it) rep.encoder_updates += encoder_update_due(it);
  const double sim = rep.iterations * rep.offspring / rep.evals_per_s;
  const double archive = rep.iterations * (rep.insert_batch_s + rep.refill_s / 10);
  const double encoder = rep.encoder_updates * rep.update_training_s;
  rep.projected_run_s = sim + archive + encoder;
  rep.simulation_share = sim / rep.projected_run_s;
  rep.archive_share = archive / rep.projected_run_s;
  rep.encoder_share = encoder / rep.projected_run_s;
}

}  // namespace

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

  AutoEncoderConfig ae;
  ae.threads = threads;
  Rng rng(seed);
  // the run's pipeline: latents z-scored over the container (descriptor_normalisation.h)
  NormalisedDescriptors source(
      std::make_unique<LearnedDescriptors>(std::make_unique<ConvAutoEncoder>(ae, rng)));
  const RowMatrix descriptors =
      time_encoder(source, pointers(individuals, 0, archive_size), rng, rep, progress);
  time_archive(source, individuals, descriptors, rep);
  project_run(rep);
  report(progress, 1.0);
  return rep;
}

}  // namespace ruda
