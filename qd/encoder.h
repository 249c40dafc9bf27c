// Encoders: learn a low-dimensional descriptor from observations (one row per individual).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "qd/rng.h"
#include "qd/types.h"

namespace ruda {

// what one training did
struct TrainingReport {
  double train_loss = std::numeric_limits<double>::quiet_NaN();       // MSE, normalised units
  double validation_loss = std::numeric_limits<double>::quiet_NaN();  // MSE on held-out rows
  int epochs = 0;
  int rows = 0;
  double seconds = 0;
};

// per-feature z-score: (x - mean) / (std + offset), std the population's (divided by n), as the
// lab's RescaleFeature (AURORA, cpp/modifier/preprocessor.hpp). The encoders fit it to their
// inputs at every training (offset 1e-3); the descriptor normalisation to the container's
// descriptors (offset 0), where a feature without spread is only centred (scale 1) rather than
// divided by zero
struct FeatureScaling {
  Eigen::VectorXd mean, scale;  // scale = 1 / (std + offset), or 1 where that is 0
  void fit(const RowMatrix& rows, double offset = 1e-3);
  RowMatrix apply(const RowMatrix& rows) const;
  bool fitted() const { return mean.size() > 0; }
};

class Encoder {
 public:
  virtual ~Encoder() = default;
  virtual int latent_dimension() const = 0;
  virtual int input_dimension() const = 0;
  // fits the encoder to observations; every random draw comes from rng. weights carry over
  // between calls when the encoder has any
  virtual TrainingReport train(const RowMatrix& observations, Rng& rng) = 0;
  // the descriptors of observations (n x latent); throws std::logic_error before any training
  virtual RowMatrix encode(const RowMatrix& observations) const = 0;
  // the reconstruction MSE of observations in normalised units
  virtual double reconstruction_loss(const RowMatrix& observations) const = 0;
  // true when encode gives each row the same bits whatever the other rows of the call and its
  // place among them: a descriptor source may then keep an individual's latent
  virtual bool encodes_rows_independently() const { return false; }

  // new, over the whole process, whenever encode may give other values: at construction, at
  // every training and every restored state
  std::uint64_t revision() const { return revision_; }

 protected:
  // every change to what encode computes calls this
  void weights_changed() { revision_ = next_revision(); }

 private:
  static std::uint64_t next_revision();
  std::uint64_t revision_ = next_revision();
};

}  // namespace ruda
