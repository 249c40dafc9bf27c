// The DART module (build/libruda_dart.so): mjModel -> DART world (dart_translation.cc), and DART
// seen as an EpisodeSimulator (dart_simulator.cc), behind the DartModel interface of
// dart_backend.h. Compiled for baseline x86-64 so that DART's Eigen objects keep the layout
// libdart was built with; nothing of DART or Eigen leaves the module.
#if defined(__AVX__)
#error "the DART module must be compiled for baseline x86-64 (see engine/dart_backend.h)"
#endif

#include <memory>
#include <stdexcept>
#include <string>

#include "engine/dart/dart_backend.h"
#include "engine/dart/dart_translation.h"

namespace ruda::dart_module {
namespace {

class Model final : public DartModel {
 public:
  Model(const mjModel* m, const DartOptions& o)
      : shared_(std::make_shared<Translation>()), t_(*shared_) {
    translate(m, o, t_);
  }

  std::unique_ptr<EpisodeSimulator> make_simulator() const override {
    return dart_module::make_simulator(shared_);
  }
  double timestep() const override { return t_.world->getTimeStep(); }
  std::string collision() const override { return t_.collision; }
  std::string floor() const override { return t_.floor; }

  DartBodyFacts body(int b) const override {
    DartBodyFacts f;
    const BodyNode* n = t_.world->getSkeleton("robot")->getBodyNode(t_.body_names.at(b));
    if (!n) throw std::invalid_argument("body " + std::to_string(b) + " is not in the robot");
    const auto& inertia = n->getInertia();
    f.mass = inertia.getMass();
    for (int k = 0; k < 3; ++k) f.com[k] = inertia.getLocalCOM()[k];
    const Eigen::Matrix3d moment = inertia.getMoment();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f.inertia[3 * r + c] = moment(r, c);
    return f;
  }

  DartJointFacts joint(int j) const override {
    const auto* joint = t_.world->getSkeleton("robot")->getJoint(name_of(t_.m, mjOBJ_JOINT, j));
    const auto* revolute = dynamic_cast<const RevoluteJoint*>(joint);
    if (!revolute) throw std::invalid_argument("joint " + std::to_string(j) + " is not a hinge");
    DartJointFacts f;
    f.lower = revolute->getPositionLowerLimit(0);
    f.upper = revolute->getPositionUpperLimit(0);
    f.limited = revolute->areLimitsEnforced();
    f.velocity_lower = revolute->getVelocityLowerLimit(0);
    f.velocity_upper = revolute->getVelocityUpperLimit(0);
    f.damping = revolute->getDampingCoefficient(0);
    for (int k = 0; k < 3; ++k) f.axis[k] = revolute->getAxis()[k];
    return f;
  }

 private:
  std::shared_ptr<Translation> shared_;
  Translation& t_;
};

}  // namespace
}  // namespace ruda::dart_module

// the module's one entry point (dlsym'd by engine/dart_loader.cc); errors travel as text, with
// kind 1 for an untranslatable model or option and 2 for anything else
extern "C" __attribute__((visibility("default"))) ruda::DartModel* ruda_dart_make_model(
    const mjModel* m, const ruda::DartOptions* options, std::string* error, int* kind) {
  try {
    return new ruda::dart_module::Model(m, *options);
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    *kind = 1;
  } catch (const std::exception& e) {
    *error = e.what();
    *kind = 2;
  }
  return nullptr;
}
