// Distances in descriptor space. The archive only ever asks "how far is every elite from this
// point, as this point sees it", so a metric may be asymmetric (RUDA's relevance metric scales
// by the relevance of the point it is seen from).
#pragma once

#include <Eigen/Core>

#include "qd/types.h"

namespace ruda {

class Metric {
 public:
  virtual ~Metric() = default;

  // out(i) = distance from `from` to points.row(i), seen from `from`
  virtual void distances_from(const Eigen::Ref<const Eigen::VectorXd>& from,
                              const Eigen::Ref<const RowMatrix>& points,
                              Eigen::VectorXd& out) const = 0;

  // how much the metric stretches Euclidean distances seen from point (1 for Euclidean); the
  // loop rescales the threshold by the change of its median over the iteration's offspring when
  // the relevance buffer changes
  virtual double stretch(const Eigen::Ref<const Eigen::VectorXd>&) const { return 1.0; }
};

// the Euclidean norm of the difference
class EuclideanMetric : public Metric {
 public:
  void distances_from(const Eigen::Ref<const Eigen::VectorXd>& from,
                      const Eigen::Ref<const RowMatrix>& points,
                      Eigen::VectorXd& out) const override;
};

// the Euclidean distances from `from` to every row of points
void euclidean_distances(const Eigen::Ref<const Eigen::VectorXd>& from,
                         const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out);

}  // namespace ruda
