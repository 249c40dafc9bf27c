#include "qd/distance_metric.h"

namespace ruda {

void euclidean_distances(const Eigen::Ref<const Eigen::VectorXd>& from,
                         const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out) {
  out = (points.rowwise() - from.transpose()).rowwise().norm();
}

void Metric::stretched_distances(const Eigen::Ref<const Eigen::VectorXd>& from, double stretch,
                                 const Eigen::Ref<const RowMatrix>& points, Eigen::VectorXd& out) {
  euclidean_distances(from, points, out);
  if (stretch != 1.0) out *= stretch;  // exact either way: this only saves the pass
}

}  // namespace ruda
