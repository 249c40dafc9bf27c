#include "engine/evaluation.h"

namespace ruda {

const char* status_name(Status status) {
  switch (status) {
    case Status::kValid:
      return "valid";
    case Status::kBadGenome:
      return "bad_genome";
    case Status::kNumericalFailure:
      return "numerical_failure";
    case Status::kFlyingOff:
      return "flying_off";
    case Status::kCapacityExceeded:
      return "capacity_exceeded";
    case Status::kSimulatorError:
      return "simulator_error";
  }
  return "unknown";
}

}  // namespace ruda
