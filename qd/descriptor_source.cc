#include "qd/descriptor_source.h"

#include <stdexcept>
#include <string>

namespace ruda {

std::vector<const Individual*> pointers_to(const std::vector<Individual>& individuals) {
  std::vector<const Individual*> out;
  out.reserve(individuals.size());
  for (const auto& i : individuals) out.push_back(&i);
  return out;
}

RowMatrix observation_rows(const std::vector<const Individual*>& individuals) {
  if (individuals.empty()) return {};
  const auto d = static_cast<Eigen::Index>(individuals.front()->observation.size());
  RowMatrix rows(static_cast<Eigen::Index>(individuals.size()), d);
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    const auto& obs = individuals[i]->observation;
    if (static_cast<Eigen::Index>(obs.size()) != d) {
      throw std::invalid_argument("observations of different sizes");
    }
    rows.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::RowVectorXd>(obs.data(), d);
  }
  return rows;
}

RowMatrix LearnedDescriptors::describe(const std::vector<const Individual*>& individuals) const {
  if (individuals.empty()) return RowMatrix(0, dimension());
  if (!encoder_->encodes_rows_independently()) {
    return encoder_->encode(observation_rows(individuals));
  }
  // only the individuals this encoder has not described yet are encoded: the rest keep the
  // bits encoding would give them again
  const std::uint64_t revision = encoder_->revision();
  std::vector<const Individual*> fresh;
  for (const Individual* i : individuals) {
    if (i->cached_latent_revision != revision) fresh.push_back(i);
  }
  if (!fresh.empty()) {
    const RowMatrix latents = encoder_->encode(observation_rows(fresh));
    for (std::size_t r = 0; r < fresh.size(); ++r) {
      fresh[r]->cached_latent = latents.row(static_cast<Eigen::Index>(r)).transpose();
      fresh[r]->cached_latent_revision = revision;
    }
  }
  RowMatrix out(static_cast<Eigen::Index>(individuals.size()), dimension());
  for (std::size_t r = 0; r < individuals.size(); ++r) {
    out.row(static_cast<Eigen::Index>(r)) = individuals[r]->cached_latent.transpose();
  }
  return out;
}

TrainingReport LearnedDescriptors::learn(const std::vector<const Individual*>& individuals,
                                         Rng& rng) {
  TrainingReport r = encoder_->train(observation_rows(individuals), rng);
  trained_ = true;
  return r;
}

RowMatrix MeanStreamDescriptors::describe(const std::vector<const Individual*>& individuals) const {
  RowMatrix out(static_cast<Eigen::Index>(individuals.size()), streams_);
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    const auto& obs = individuals[i]->observation;
    if (static_cast<int>(obs.size()) != streams_ * samples_) {
      throw std::invalid_argument("observation has " + std::to_string(obs.size()) +
                                  " values, expected " + std::to_string(streams_ * samples_));
    }
    for (int s = 0; s < streams_; ++s) {
      double sum = 0;
      for (int t = 0; t < samples_; ++t) sum += obs[s * samples_ + t];
      out(static_cast<Eigen::Index>(i), s) = sum / samples_;
    }
  }
  return out;
}

RowMatrix HandCodedDescriptors::describe(const std::vector<const Individual*>& individuals) const {
  RowMatrix out(static_cast<Eigen::Index>(individuals.size()), dimension_);
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    if (individuals[i]->hand_descriptor.size() != dimension_) {
      throw std::invalid_argument("hand-coded descriptor of the wrong size");
    }
    out.row(static_cast<Eigen::Index>(i)) = individuals[i]->hand_descriptor.transpose();
  }
  return out;
}

bool encoder_update_due(int iteration, int first_gap) {
  // updates at 0, g, 3g, 6g, 10g, ...: the triangular numbers times g
  if (iteration % first_gap != 0) return false;
  long m = iteration / first_gap, t = 0;
  for (long k = 0; t < m; ++k) t += k + 1;
  return t == m;
}

}  // namespace ruda
