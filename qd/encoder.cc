#include "qd/encoder.h"

#include <atomic>

namespace ruda {

void FeatureScaling::fit(const RowMatrix& rows, double offset) {
  const double n = static_cast<double>(rows.rows());
  mean = rows.colwise().mean().transpose();
  Eigen::VectorXd var = (rows.rowwise() - mean.transpose()).colwise().squaredNorm().transpose() / n;
  const Eigen::ArrayXd spread = var.array().sqrt() + offset;
  scale = (spread > 0).select(spread.inverse(), 1.0).matrix();
}

std::uint64_t Encoder::next_revision() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

RowMatrix FeatureScaling::apply(const RowMatrix& rows) const {
  return (rows.rowwise() - mean.transpose()).array().rowwise() * scale.transpose().array();
}

}  // namespace ruda
