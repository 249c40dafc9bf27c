// Distances in descriptor space. Every metric here is a Euclidean distance stretched by a factor
// of the point it is seen from: the archive only ever asks "how far is every elite from this
// point, as this point sees it", so a metric may be asymmetric (RUDA's relevance metric scales
// by the relevance of the point it is seen from, relevance.h). The factor depends on the point
// alone, so the archive computes it once per candidate and caches its elites' until the metric's
// revision changes.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "qd/types.h"

namespace ruda {

class Metric {
 public:
  virtual ~Metric() = default;

  // how much the metric stretches Euclidean distances seen from point (1 for Euclidean); the
  // loop also rescales the threshold by the change of its median over the iteration's offspring
  // when the relevance buffer changes
  virtual double stretch(const Eigen::Ref<const Eigen::VectorXd>&) const { return 1.0; }

  // changes whenever stretch may give another value for some point (a new relevance buffer)
  virtual std::uint64_t revision() const { return 0; }

  // out(i) = distance from `from` to points.row(i), seen from `from`
  void distances_from(const Eigen::Ref<const Eigen::VectorXd>& from,
                      const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out) const {
    stretched_distances(from, stretch(from), points, out);
  }

  // the same, with from's stretch already known
  static void stretched_distances(const Eigen::Ref<const Eigen::VectorXd>& from, double stretch,
                                  const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out);
};

// the Euclidean norm of the difference
class EuclideanMetric : public Metric {};

// the Euclidean distances from `from` to every row of points
void euclidean_distances(const Eigen::Ref<const Eigen::VectorXd>& from,
                         const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out);

}  // namespace ruda
