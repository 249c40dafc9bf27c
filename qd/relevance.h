// RUDA's relevance: a circular buffer of the individuals a task solver used, and the metric
// that grows denser near them.
//
//   relevance(b) = 1 / (mean Euclidean distance from b to its k nearest buffer members)
//   metric(indiv, x) = relevance(b_indiv) * ||b_indiv - b_x||
//
// seen from the individual being inserted (for every archive distance and novelty). With an
// empty buffer the metric is the Euclidean one. A mean distance of zero (a point sitting on k
// identical members) is floored at 1e-12 so relevance stays finite.
#pragma once

#include <cstdint>
#include <vector>

#include "qd/descriptor_source.h"
#include "qd/distance_metric.h"
#include "qd/types.h"

namespace ruda {

class RelevanceBuffer {
 public:
  explicit RelevanceBuffer(std::size_t capacity = 200) : capacity_(capacity) {}

  // appends, overwriting the oldest member once full
  void push(const Individual& individual, const Eigen::VectorXd& descriptor);
  // recomputes every member's descriptor (after an encoder update)
  void redescribe(const DescriptorSource& source);

  std::size_t size() const { return members_.size(); }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return members_.empty(); }
  // members in slot order; slot next() is overwritten next
  const std::vector<Individual>& members() const { return members_; }
  std::size_t next() const { return next_; }
  // (size x dimension)
  const RowMatrix& descriptors() const { return descriptors_; }

  // restores a buffer (checkpoints): members, descriptors and the next slot
  void restore(std::vector<Individual> members, RowMatrix descriptors, std::size_t next);

  // counts the changes to the descriptors (pushes, re-descriptions, restores)
  std::uint64_t revision() const { return revision_; }

 private:
  std::size_t capacity_;
  std::uint64_t revision_ = 0;
  std::size_t next_ = 0;
  std::vector<Individual> members_;
  RowMatrix descriptors_;
};

class RelevanceMetric : public Metric {
 public:
  // buffer must outlive the metric; k nearest members (fewer while the buffer holds fewer)
  RelevanceMetric(const RelevanceBuffer& buffer, int k = 15) : buffer_(buffer), k_(k) {}

  // 1 / mean distance to the k nearest members; 1 for an empty buffer
  double relevance(const Eigen::Ref<const Eigen::VectorXd>& descriptor) const;

  double stretch(const Eigen::Ref<const Eigen::VectorXd>& point) const override {
    return relevance(point);
  }
  std::uint64_t revision() const override { return buffer_.revision(); }

 private:
  const RelevanceBuffer& buffer_;
  int k_;
};

}  // namespace ruda
