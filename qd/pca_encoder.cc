#include "qd/pca_encoder.h"

#include <Eigen/SVD>
#include <chrono>
#include <stdexcept>

namespace ruda {

PcaEncoder::PcaEncoder(int input_dimension, PcaConfig config)
    : input_dimension_(input_dimension), config_(config) {
  if (config.components < 1 || config.components > input_dimension) {
    throw std::invalid_argument("PCA components must be in [1, input dimension]");
  }
}

RowMatrix PcaEncoder::centred(const RowMatrix& x) const {
  if (basis_.size() == 0) throw std::logic_error("PCA encoder used before training");
  if (x.cols() != input_dimension_) throw std::invalid_argument("observation of the wrong size");
  RowMatrix s = config_.standardize ? scaling_.apply(x) : x;
  return s.rowwise() - mean_.transpose();
}

TrainingReport PcaEncoder::train(const RowMatrix& x, Rng&) {
  auto t0 = std::chrono::steady_clock::now();
  if (x.rows() < 2) throw std::invalid_argument("PCA needs at least two observations");
  if (x.cols() != input_dimension_) throw std::invalid_argument("observation of the wrong size");
  if (config_.standardize) scaling_.fit(x);
  RowMatrix s = config_.standardize ? scaling_.apply(x) : x;
  mean_ = s.colwise().mean().transpose();
  s.rowwise() -= mean_.transpose();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(s, Eigen::ComputeThinV);
  const int k = std::min<int>(config_.components, static_cast<int>(svd.matrixV().cols()));
  basis_ = Eigen::MatrixXd::Zero(input_dimension_, config_.components);
  basis_.leftCols(k) = svd.matrixV().leftCols(k);
  weights_changed();
  TrainingReport r;
  r.rows = static_cast<int>(x.rows());
  r.epochs = 1;
  r.train_loss = reconstruction_loss(x);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

RowMatrix PcaEncoder::encode(const RowMatrix& x) const { return centred(x) * basis_; }

double PcaEncoder::reconstruction_loss(const RowMatrix& x) const {
  RowMatrix c = centred(x);
  RowMatrix back = (c * basis_) * basis_.transpose();
  return (back - c).squaredNorm() / static_cast<double>(c.size());
}

}  // namespace ruda
