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

bool NormalisedDescriptors::fit_to_container(const std::vector<const Individual*>& container,
                                             RowMatrix* described) {
  if (container.empty() || !raw_->ready()) {
    statistics_ = {};
    if (described) *described = describe(container);
    return true;
  }
  RowMatrix raw = raw_->describe(container);
  statistics_.fit(raw, 0.0);
  if (described) *described = statistics_.apply(raw);
  return true;
}

}  // namespace ruda
