// The unstructured archive shared by every variant (Cully & Demiris 2018, as in AURORA).
//
// A candidate is added when its nearest elite is farther than the threshold l. Otherwise it is
// rejected when its second-nearest elite is closer than (1 - epsilon) l, and else it replaces its
// nearest elite when it epsilon-dominates it on (novelty, fitness):
//   f >= (1 - sign(f_nn) eps) f_nn  and  nov >= (1 - sign(nov_nn) eps) nov_nn  and
//   (f - f_nn) |nov_nn| > -(nov - nov_nn) |f_nn|.
// Without a fitness (either side kNoFitness: the RUDA and R-MeS variants) it replaces the nearest
// elite when its novelty is strictly higher. Novelty is the mean distance to the k nearest
// elites (fewer when the archive holds fewer), the nearest elite's own novelty excluding itself.
// Every distance is the metric's, seen from the individual being inserted (or, for the nearest
// elite's novelty, from that elite): the archive never assumes symmetry.
//
// Cost: one distance pass from the candidate gives its novelty and its two nearest elites; a
// candidate that competes costs a second pass, from its nearest elite. The metric's stretch is
// computed once per candidate and cached per elite until the metric's revision changes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "qd/distance_metric.h"
#include "qd/types.h"

namespace ruda {

enum class AddStatus : std::uint8_t { kAdded, kReplaced, kRejected };

struct ArchiveConfig {
  double epsilon = 0.1;  // dominance slack, in (0, 1)
  int k = 15;            // neighbours in the novelty score
};

// not thread-safe: one thread adds at a time
class Archive {
 public:
  // metric must outlive the archive (or be replaced with set_metric first)
  Archive(ArchiveConfig config, const Metric* metric, double threshold);

  // tries to insert ind with its descriptor; returns what happened. With `novelty`, also the
  // candidate's novelty in the archive as it was (0 for an empty one), from the same pass
  AddStatus add(Individual ind, const Eigen::VectorXd& descriptor, double* novelty = nullptr);

  // empties the archive and re-adds every elite in slot order with new descriptors (one row per
  // elite, in slot order: the current ones when only the threshold or the metric changed);
  // returns how many were kept
  std::size_t refill(RowMatrix descriptors);

  // the mean distance from descriptor to its k nearest elites, skipping slot `exclude` (-1: none)
  double novelty(const Eigen::VectorXd& descriptor, std::ptrdiff_t exclude = -1) const;

  void set_threshold(double l) { threshold_ = l; }
  double threshold() const { return threshold_; }
  void set_metric(const Metric* metric) {
    metric_ = metric;
    elite_stretch_.clear();
  }
  const Metric& metric() const { return *metric_; }
  const ArchiveConfig& config() const { return config_; }

  std::size_t size() const { return elites_.size(); }
  bool empty() const { return elites_.empty(); }
  int dimension() const { return static_cast<int>(descriptors_.cols()); }
  const Individual& elite(std::size_t slot) const { return elites_[slot]; }
  const std::vector<Individual>& elites() const { return elites_; }

  // the elites' descriptors, one row per slot  (size x dimension)
  Eigen::Ref<const RowMatrix> descriptors() const { return descriptors_.topRows(size()); }

  void clear();

  // replaces the contents as they were saved (checkpoints): elites and their descriptors, one
  // row per elite in slot order
  void restore(std::vector<Individual> elites, RowMatrix descriptors);

 private:
  void append(Individual&& ind, const Eigen::VectorXd& descriptor, double stretch);
  double mean_of_k_smallest(Eigen::VectorXd& distances, std::ptrdiff_t exclude) const;
  // the metric's stretch at an elite, from the cache when the metric has not changed since
  double elite_stretch(std::size_t slot) const;
  // drops the cached stretches when the metric's revision moved on
  void check_stretch_cache() const;

  ArchiveConfig config_;
  const Metric* metric_;
  double threshold_;
  std::vector<Individual> elites_;
  RowMatrix descriptors_;            // (capacity x dimension); rows past size() unused
  mutable Eigen::VectorXd scratch_;  // distances of the last query
  // the metric's stretch per slot (NaN: not known), valid for the metric's revision below
  mutable std::vector<double> elite_stretch_;
  mutable std::uint64_t stretch_revision_ = 0;
};

// true when (nov, f) epsilon-dominates (nov_nn, f_nn) by the rule above
bool epsilon_dominates(double nov, double f, double nov_nn, double f_nn, double epsilon);

}  // namespace ruda
