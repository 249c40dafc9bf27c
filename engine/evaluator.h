// The seam between QD and simulation: genomes in, per-genome results out.
#pragma once

#include <span>
#include <vector>

#include "engine/evaluation.h"

namespace ruda {

// evaluates batches of genomes. one batch at a time: submit(), then next() until it returns
// false. results arrive in completion order, each carrying its genome's index in the batch, so
// the caller can work on early results while the rest are still being simulated. a local
// OpenMP evaluator and a distributed one share this interface. not safe to call from several
// threads at once
class Evaluator {
 public:
  virtual ~Evaluator() = default;

  // starts evaluating genomes (copied; the span need not outlive the call)
  virtual void submit(std::span<const Genome> genomes) = 0;

  // the next finished result of the current batch; false once all have been handed out
  virtual bool next(EvaluationResult& result) = 0;

  // worker threads (or, for a distributed evaluator, cores over all workers)
  virtual int concurrency() const = 0;

  // evaluates genomes and returns the results in the genomes' order
  std::vector<EvaluationResult> evaluate(std::span<const Genome> genomes) {
    submit(genomes);
    std::vector<EvaluationResult> out(genomes.size());
    EvaluationResult r;
    while (next(r)) out[r.index] = std::move(r);
    return out;
  }
};

}  // namespace ruda
