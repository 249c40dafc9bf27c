// Principal component analysis as an encoder (Cully 2019's AURORA-PCA).
#pragma once

#include "qd/encoder.h"

namespace ruda {

struct PcaConfig {
  int components = 10;
  bool standardize = true;  // z-score features first (as the auto-encoder does)
};

class PcaEncoder : public Encoder {
 public:
  PcaEncoder(int input_dimension, PcaConfig config);
  int latent_dimension() const override { return config_.components; }
  int input_dimension() const override { return input_dimension_; }
  // the principal directions of observations (SVD of the centred rows); rng is unused
  TrainingReport train(const RowMatrix& observations, Rng& rng) override;
  RowMatrix encode(const RowMatrix& observations) const override;
  double reconstruction_loss(const RowMatrix& observations) const override;
  // (input x components), orthonormal columns, by decreasing variance
  const Eigen::MatrixXd& components() const { return basis_; }

 private:
  RowMatrix centred(const RowMatrix& observations) const;

  int input_dimension_;
  PcaConfig config_;
  FeatureScaling scaling_;
  Eigen::VectorXd mean_;  // of the (scaled) rows
  Eigen::MatrixXd basis_;
};

}  // namespace ruda
