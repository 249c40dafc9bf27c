// The DART backend's loader in a build without DART 6.12 (RUDA_DART=OFF, or AUTO and not
// found): the backend is unavailable, and says which option and packages would build it.
#include <stdexcept>

#include "engine/dart/dart_backend.h"

namespace ruda {
namespace {

constexpr const char* kDartMissing =
    "this ruda was built without the DART backend (install libdart-dev, "
    "libdart-external-ikfast-dev, libdart-collision-ode-dev and libdart-collision-bullet-dev, "
    "and configure with -DRUDA_DART=ON)";

}  // namespace

bool dart_backend_available(std::string* why) {
  if (why) *why = kDartMissing;
  return false;
}

std::shared_ptr<const DartModel> make_dart_model(const mjModel*, const DartOptions&) {
  throw std::runtime_error(kDartMissing);
}

}  // namespace ruda
