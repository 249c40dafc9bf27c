// Where descriptors come from: learned by an encoder, the mean of each observation stream, or
// hand-coded by the task. The QD loop asks a source to describe individuals, to fit itself to the
// container before it describes (a normalised source's statistics: descriptor_normalisation.h)
// and, for learned ones, to learn from the archive when an update is due.
#pragma once

#include <memory>
#include <vector>

#include "qd/encoder.h"
#include "qd/types.h"

namespace ruda {

class DescriptorSource {
 public:
  virtual ~DescriptorSource() = default;
  // one descriptor row per individual
  virtual RowMatrix describe(const std::vector<const Individual*>& individuals) const = 0;
  virtual int dimension() const = 0;
  // true when the descriptors are learned and change at updates
  virtual bool learns() const { return false; }
  // learns from the observations of individuals (the archive's elites)
  virtual TrainingReport learn(const std::vector<const Individual*>&, Rng&) { return {}; }
  // true once descriptors can be computed (a learned source needs a first update)
  virtual bool ready() const { return true; }
  // fits what a descriptor depends on besides its individual to the container's members;
  // returns true when that changed the descriptors describe gives (a source that depends on
  // nothing else returns false). With `described`, also the container's descriptors after the
  // fit, from the same pass over it
  virtual bool fit_to_container(const std::vector<const Individual*>& container,
                                RowMatrix* described = nullptr) {
    if (described) *described = describe(container);
    return false;
  }
};

// pointers to each of individuals, in order (what describe and learn take)
std::vector<const Individual*> pointers_to(const std::vector<Individual>& individuals);

// the observations of individuals as rows (n x observation size)
RowMatrix observation_rows(const std::vector<const Individual*>& individuals);

// AURORA and RUDA: an encoder's latent code of the observation. With an encoder that encodes
// rows independently, each individual keeps the latent it was given (Individual::cached_latent)
// until the encoder changes, so the container is encoded once per encoder, not once per
// description; describe writes those caches and so is called from one thread at a time
class LearnedDescriptors : public DescriptorSource {
 public:
  explicit LearnedDescriptors(std::unique_ptr<Encoder> encoder) : encoder_(std::move(encoder)) {}
  RowMatrix describe(const std::vector<const Individual*>& individuals) const override;
  int dimension() const override { return encoder_->latent_dimension(); }
  bool learns() const override { return true; }
  TrainingReport learn(const std::vector<const Individual*>& individuals, Rng& rng) override;
  bool ready() const override { return trained_; }
  // for checkpoints: a restored encoder is as trained as the one saved
  void set_ready(bool trained) { trained_ = trained; }
  const Encoder& encoder() const { return *encoder_; }
  Encoder& encoder() { return *encoder_; }

 private:
  std::unique_ptr<Encoder> encoder_;
  bool trained_ = false;
};

// MeS and R-MeS: the mean over time of each stream of a (streams x samples) observation
class MeanStreamDescriptors : public DescriptorSource {
 public:
  MeanStreamDescriptors(int streams, int samples) : streams_(streams), samples_(samples) {}
  RowMatrix describe(const std::vector<const Individual*>& individuals) const override;
  int dimension() const override { return streams_; }

 private:
  int streams_, samples_;
};

// HC: the task's hand-coded descriptor (Individual::hand_descriptor)
class HandCodedDescriptors : public DescriptorSource {
 public:
  explicit HandCodedDescriptors(int dimension) : dimension_(dimension) {}
  RowMatrix describe(const std::vector<const Individual*>& individuals) const override;
  int dimension() const override { return dimension_; }

 private:
  int dimension_;
};

// the encoder update schedule: iterations 0, 10, 30, 60, 100, ... (each gap `first_gap` longer)
bool encoder_update_due(int iteration, int first_gap = 10);

}  // namespace ruda
