// Descriptor normalisation as the lab's AURORA pipeline does it: a descriptor is z-scored per
// dimension with the mean and population standard deviation (epsilon 0) of the raw descriptors
// of the container it is compared with (AURORA's cpp/modifier/dimensionality_reduction.hpp,
// get_descriptor_autoencoder, with RescaleFeature from cpp/modifier/preprocessor.hpp).
//
// The statistics are refitted to the container before every description (the QD loop: an
// iteration's offspring, against the container they enter; every refill and encoder update,
// the container against itself), so elites keep the descriptors they were given until the next
// refill, as in the lab's code. A dimension without spread is only centred (the lab's code
// divides by zero there); an empty container leaves descriptors raw.
#pragma once

#include <memory>

#include "qd/descriptor_source.h"
#include "qd/encoder.h"

namespace ruda {

class NormalisedDescriptors : public DescriptorSource {
 public:
  explicit NormalisedDescriptors(std::unique_ptr<DescriptorSource> raw) : raw_(std::move(raw)) {}

  // the raw descriptors, z-scored with the last fit (raw before any)
  RowMatrix describe(const std::vector<const Individual*>& individuals) const override;
  int dimension() const override { return raw_->dimension(); }
  bool learns() const override { return raw_->learns(); }
  // a new encoder: the statistics of the old one's descriptors are dropped until the next fit
  TrainingReport learn(const std::vector<const Individual*>& individuals, Rng& rng) override;
  bool ready() const override { return raw_->ready(); }
  // the statistics of the container's raw descriptors (none for an empty container)
  bool fit_to_container(const std::vector<const Individual*>& container,
                        RowMatrix* described = nullptr) override;

  const FeatureScaling& statistics() const { return statistics_; }
  const DescriptorSource& raw() const { return *raw_; }

 private:
  std::unique_ptr<DescriptorSource> raw_;
  FeatureScaling statistics_;
};

}  // namespace ruda
