// The MPI part in a build without MPI (RUDA_MPI=OFF, or no MPI library found): every process is
// a local one; a job of several ranks, and anything that needs workers, is refused with the
// option and the package that would build it.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "engine/mpi/make_evaluator.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mpi/mpi_session_state.h"
#include "engine/mpi/mpi_worker.h"

namespace ruda {
bool mpi_built() { return false; }

void mpi_start(int*, char***) {
  const int announced = mpi_announced_size();
  if (announced > 1) {
    throw std::runtime_error("started by an MPI launcher with " + std::to_string(announced) +
                             " ranks, so each would run the whole job: " + kMpiMissing);
  }
}

void mpi_finish() {}

void mpi_abort(int code) { std::exit(code); }

void serve_mpi_worker(int) { throw std::runtime_error(std::string("MPI workers: ") + kMpiMissing); }

std::unique_ptr<Evaluator> make_mpi_evaluator(const std::string&, double, double) {
  throw std::runtime_error(std::string("distributed evaluation: ") + kMpiMissing);
}

std::optional<MpiTraffic> mpi_traffic(const Evaluator&) { return std::nullopt; }

}  // namespace ruda
