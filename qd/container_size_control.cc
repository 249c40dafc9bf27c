#include "qd/container_size_control.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ruda {

double next_threshold(double l, std::size_t size, const SizeControlConfig& c) {
  double factor = 1 - c.alpha * (static_cast<double>(c.target) - static_cast<double>(size));
  return l * std::clamp(factor, 0.5, 2.0);
}

double initial_threshold(const RowMatrix& descriptors, std::size_t target) {
  if (descriptors.rows() == 0 || descriptors.cols() == 0 || target == 0) {
    throw std::invalid_argument("initial_threshold needs descriptors and a target");
  }
  const double d = static_cast<double>(descriptors.cols());
  // the log of the volume, so that ten dimensions of small extents do not underflow
  double log_volume = 0;
  for (Eigen::Index j = 0; j < descriptors.cols(); ++j) {
    double extent = descriptors.col(j).maxCoeff() - descriptors.col(j).minCoeff();
    log_volume += std::log(std::max(extent, 1e-9));
  }
  return 0.5 * std::exp((log_volume - std::log(static_cast<double>(target))) / d);
}

}  // namespace ruda
