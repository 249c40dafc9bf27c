// The DART backend as an Evaluator: the same episodes (episode.h) on DART worlds, one per thread.
#pragma once

#include <memory>
#include <vector>

#include "engine/dart/dart_backend.h"
#include "engine/episode.h"
#include "engine/evaluator.h"

namespace ruda {

class DartEvaluator : public Evaluator {
 public:
  // m is the model the DART translation was made from (the episode plan and the controller's
  // layout come from it); builds `threads` simulators up front (<= 0: OpenMP's default), since
  // DART's set-up must not run in parallel. submit() evaluates the whole batch before returning
  DartEvaluator(const mjModel* m, std::shared_ptr<const DartModel> model, int threads);

  void submit(std::span<const Genome> genomes) override;
  bool next(EvaluationResult& result) override;
  int concurrency() const override { return static_cast<int>(simulators_.size()); }

  const EpisodePlan& plan() const { return plan_; }

 private:
  std::shared_ptr<const DartModel> model_;
  EpisodePlan plan_;
  std::vector<std::unique_ptr<EpisodeSimulator>> simulators_;
  std::vector<EvaluationResult> results_;
  std::size_t next_ = 0;
};

}  // namespace ruda
