#include "qd/relevance.h"

#include <algorithm>
#include <stdexcept>

namespace ruda {

void RelevanceBuffer::push(const Individual& individual, const Eigen::VectorXd& descriptor) {
  if (capacity_ == 0) return;
  if (!members_.empty() && descriptor.size() != descriptors_.cols()) {
    throw std::invalid_argument("buffer descriptor of the wrong dimension");
  }
  if (members_.size() < capacity_) {
    members_.push_back(individual);
    descriptors_.conservativeResize(static_cast<Eigen::Index>(members_.size()), descriptor.size());
    descriptors_.row(descriptors_.rows() - 1) = descriptor.transpose();
  } else {
    members_[next_] = individual;
    descriptors_.row(static_cast<Eigen::Index>(next_)) = descriptor.transpose();
  }
  next_ = (next_ + 1) % capacity_;
  ++revision_;
}

void RelevanceBuffer::redescribe(const DescriptorSource& source) {
  if (members_.empty()) return;
  descriptors_ = source.describe(pointers_to(members_));
  ++revision_;
}

void RelevanceBuffer::restore(std::vector<Individual> members, RowMatrix descriptors,
                              std::size_t next) {
  if (members.size() > capacity_ ||
      static_cast<Eigen::Index>(members.size()) != descriptors.rows() ||
      (next >= capacity_ && capacity_ > 0)) {
    throw std::invalid_argument("inconsistent relevance buffer");
  }
  members_ = std::move(members);
  descriptors_ = std::move(descriptors);
  next_ = next;
  ++revision_;
}

double RelevanceMetric::relevance(const Eigen::Ref<const Eigen::VectorXd>& descriptor) const {
  if (buffer_.empty()) return 1.0;
  Eigen::VectorXd d;
  euclidean_distances(descriptor, buffer_.descriptors(), d);
  const Eigen::Index k = std::min<Eigen::Index>(k_, d.size());
  std::nth_element(d.data(), d.data() + (k - 1), d.data() + d.size());
  const double mean = d.head(k).sum() / static_cast<double>(k);
  return 1.0 / std::max(mean, 1e-12);
}

}  // namespace ruda
