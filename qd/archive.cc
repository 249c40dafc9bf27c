#include "qd/archive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ruda {
namespace {

double sign(double x) { return (x > 0) - (x < 0); }

}  // namespace

bool epsilon_dominates(double nov, double f, double nov_nn, double f_nn, double epsilon) {
  return f >= (1 - sign(f_nn) * epsilon) * f_nn && nov >= (1 - sign(nov_nn) * epsilon) * nov_nn &&
         (f - f_nn) * std::abs(nov_nn) > -(nov - nov_nn) * std::abs(f_nn);
}

Archive::Archive(ArchiveConfig config, const Metric* metric, double threshold)
    : config_(config), metric_(metric), threshold_(threshold) {
  if (!(config.epsilon > 0 && config.epsilon < 1)) {
    throw std::invalid_argument("archive epsilon must be in (0, 1)");
  }
  if (config.k < 1) throw std::invalid_argument("archive k must be at least 1");
}

void Archive::clear() {
  elites_.clear();
  elite_stretch_.clear();
}

void Archive::restore(std::vector<Individual> elites, RowMatrix descriptors) {
  if (static_cast<Eigen::Index>(elites.size()) != descriptors.rows()) {
    throw std::invalid_argument("restore needs one descriptor per elite");
  }
  elites_ = std::move(elites);
  descriptors_ = std::move(descriptors);
  if (descriptors_.rows() == 0) descriptors_.resize(0, 0);
  elite_stretch_.clear();
}

void Archive::check_stretch_cache() const {
  if (metric_->revision() != stretch_revision_ || elite_stretch_.size() != elites_.size()) {
    elite_stretch_.assign(elites_.size(), std::numeric_limits<double>::quiet_NaN());
    stretch_revision_ = metric_->revision();
  }
}

double Archive::elite_stretch(std::size_t slot) const {
  check_stretch_cache();
  double& s = elite_stretch_[slot];
  if (std::isnan(s)) s = metric_->stretch(descriptors_.row(static_cast<Eigen::Index>(slot)));
  return s;
}

void Archive::append(Individual&& ind, const Eigen::VectorXd& descriptor, double stretch) {
  if (elites_.empty()) {
    descriptors_.resize(std::max<Eigen::Index>(descriptors_.rows(), 64), descriptor.size());
  } else if (descriptor.size() != descriptors_.cols()) {
    throw std::invalid_argument("descriptor has " + std::to_string(descriptor.size()) +
                                " dimensions, the archive " + std::to_string(descriptors_.cols()));
  }
  const auto n = static_cast<Eigen::Index>(elites_.size());
  if (n == descriptors_.rows()) descriptors_.conservativeResize(2 * n, Eigen::NoChange);
  descriptors_.row(n) = descriptor.transpose();
  elites_.push_back(std::move(ind));
  elite_stretch_.push_back(stretch);
}

double Archive::mean_of_k_smallest(Eigen::VectorXd& d, std::ptrdiff_t exclude) const {
  if (exclude >= 0) d[exclude] = std::numeric_limits<double>::infinity();
  const Eigen::Index n = d.size() - (exclude >= 0 ? 1 : 0);
  if (n <= 0) return 0;
  const Eigen::Index k = std::min<Eigen::Index>(config_.k, n);
  std::nth_element(d.data(), d.data() + (k - 1), d.data() + d.size());
  double sum = 0;
  for (Eigen::Index i = 0; i < k; ++i) sum += d[i];
  return sum / k;
}

double Archive::novelty(const Eigen::VectorXd& descriptor, std::ptrdiff_t exclude) const {
  if (empty()) return 0;
  metric_->distances_from(descriptor, descriptors(), scratch_);
  return mean_of_k_smallest(scratch_, exclude);
}

AddStatus Archive::add(Individual ind, const Eigen::VectorXd& descriptor, double* novelty) {
  check_stretch_cache();
  const double stretch = metric_->stretch(descriptor);
  if (novelty) *novelty = 0;
  if (elites_.empty()) {
    append(std::move(ind), descriptor, stretch);
    return AddStatus::kAdded;
  }
  if (descriptor.size() != descriptors_.cols()) {
    throw std::invalid_argument("descriptor has " + std::to_string(descriptor.size()) +
                                " dimensions, the archive " + std::to_string(descriptors_.cols()));
  }

  // one pass from the candidate: its two nearest elites, then its novelty (which reorders the
  // distances, so the two are read first)
  Metric::stretched_distances(descriptor, stretch, descriptors(), scratch_);
  Eigen::Index nn = 0, second = -1;
  for (Eigen::Index i = 1; i < scratch_.size(); ++i) {
    if (scratch_[i] < scratch_[nn]) {
      second = nn;
      nn = i;
    } else if (second < 0 || scratch_[i] < scratch_[second]) {
      second = i;
    }
  }
  const double d_nn = scratch_[nn];
  const double d_second = second >= 0 ? scratch_[second] : 0;
  const bool competes =
      d_nn <= threshold_ && !(second >= 0 && d_second < (1 - config_.epsilon) * threshold_);
  double nov = 0;
  if (novelty || competes) nov = mean_of_k_smallest(scratch_, -1);
  if (novelty) *novelty = nov;
  if (d_nn > threshold_) {
    append(std::move(ind), descriptor, stretch);
    return AddStatus::kAdded;
  }
  if (!competes) return AddStatus::kRejected;

  // compete with the nearest elite on novelty (and fitness when both have one), its novelty
  // seen from itself
  Metric::stretched_distances(descriptors_.row(nn), elite_stretch(static_cast<std::size_t>(nn)),
                              descriptors(), scratch_);
  const double nov_nn = mean_of_k_smallest(scratch_, nn);
  const double f = ind.fitness, f_nn = elites_[nn].fitness;
  const bool wins = (std::isnan(f) || std::isnan(f_nn))
                        ? nov > nov_nn
                        : epsilon_dominates(nov, f, nov_nn, f_nn, config_.epsilon);
  if (!wins) return AddStatus::kRejected;
  elites_[nn] = std::move(ind);
  descriptors_.row(nn) = descriptor.transpose();
  elite_stretch_[static_cast<std::size_t>(nn)] = stretch;
  return AddStatus::kReplaced;
}

std::size_t Archive::refill(RowMatrix descriptors) {
  if (static_cast<std::size_t>(descriptors.rows()) != elites_.size()) {
    throw std::invalid_argument("refill needs one descriptor per elite");
  }
  std::vector<Individual> old = std::move(elites_);
  clear();
  for (std::size_t i = 0; i < old.size(); ++i) {
    add(std::move(old[i]), descriptors.row(static_cast<Eigen::Index>(i)).transpose());
  }
  return elites_.size();
}

}  // namespace ruda
