#include "qd/descriptor_normalisation.h"

namespace ruda {

RowMatrix NormalisedDescriptors::describe(const std::vector<const Individual*>& individuals) const {
  RowMatrix raw = raw_->describe(individuals);
  return statistics_.fitted() ? statistics_.apply(raw) : raw;
}

TrainingReport NormalisedDescriptors::learn(const std::vector<const Individual*>& individuals,
                                            Rng& rng) {
  statistics_ = {};
  return raw_->learn(individuals, rng);
}

bool NormalisedDescriptors::fit_to_container(const std::vector<const Individual*>& container) {
  if (container.empty() || !raw_->ready()) {
    statistics_ = {};
  } else {
    statistics_.fit(raw_->describe(container), 0.0);
  }
  return true;
}

}  // namespace ruda
