#include "qd/metric.h"

namespace ruda {

void euclidean_distances(const Eigen::Ref<const Eigen::VectorXd>& from,
                         const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out) {
  out = (points.rowwise() - from.transpose()).rowwise().norm();
}

void EuclideanMetric::distances_from(const Eigen::Ref<const Eigen::VectorXd>& from,
                                     const Eigen::Ref<const RowMatrix>& points,
                                     Eigen::VectorXd& out) const {
  euclidean_distances(from, points, out);
}

}  // namespace ruda
