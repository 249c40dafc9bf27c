// The QD side of the evaluation seam: genomes in, individuals out, in completion order.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "qd/types.h"

namespace ruda {

// one evaluated genome; when !valid, individual holds only the genome
struct Scored {
  std::int64_t index = -1;  // position of the genome in its batch
  bool valid = false;
  std::string reason;  // why not valid
  Individual individual;
};

// evaluates batches: submit(), then next() until it returns false (as engine/evaluator.h; the
// tasks/ layer adapts a simulation evaluator to this). one thread only
class Scorer {
 public:
  virtual ~Scorer() = default;
  virtual void submit(std::span<const Genome> genomes) = 0;
  virtual bool next(Scored& scored) = 0;
};

}  // namespace ruda
