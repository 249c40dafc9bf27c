// A cheap QD task without physics: a genome of 6 genes draws two streams of 10 samples; and a
// task solver for it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "qd/archive.h"
#include "qd/scorer.h"
#include "qd/task_solver.h"

namespace ruda::testing {

inline constexpr int kSyntheticGenes = 6;
inline constexpr int kSyntheticStreams = 2;
inline constexpr int kSyntheticSamples = 10;

// stream 0: g0 sin(t / 3) + g1 t / 10; stream 1: g2 cos(t / 2) + g3; fitness -(g4^2 + g5^2)
class SyntheticScorer : public Scorer {
 public:
  void submit(std::span<const Genome> genomes) override {
    pending_.assign(genomes.begin(), genomes.end());
    next_ = 0;
  }
  bool next(Scored& s) override {
    if (next_ >= pending_.size()) return false;
    const Genome& g = pending_[next_];
    s = Scored{};
    s.index = static_cast<std::int64_t>(next_++);
    s.valid = true;
    s.individual.observation.resize(kSyntheticStreams * kSyntheticSamples);
    for (int t = 0; t < kSyntheticSamples; ++t) {
      s.individual.observation[t] = g[0] * std::sin(t / 3.0) + g[1] * t / 10.0;
      s.individual.observation[kSyntheticSamples + t] = g[2] * std::cos(t / 2.0) + g[3];
    }
    s.individual.fitness = use_fitness ? -(g[4] * g[4] + g[5] * g[5]) : kNoFitness;
    s.individual.hand_descriptor.resize(2);
    s.individual.hand_descriptor << g[0], g[2];
    return true;
  }
  bool use_fitness = true;

 private:
  std::vector<Genome> pending_;
  std::size_t next_ = 0;
};

// the solver: the three elites of lowest first descriptor coordinate
class LowestFirstCoordinate : public TaskSolver {
 public:
  std::vector<std::size_t> solve(const Archive& a, Rng&) const override {
    std::vector<std::size_t> slots(a.size());
    for (std::size_t i = 0; i < slots.size(); ++i) slots[i] = i;
    std::sort(slots.begin(), slots.end(),
              [&](auto x, auto y) { return a.descriptors()(x, 0) < a.descriptors()(y, 0); });
    slots.resize(std::min<std::size_t>(3, slots.size()));
    return slots;
  }
};

}  // namespace ruda::testing
