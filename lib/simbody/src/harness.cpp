// SimbodyArm: ground truth on a moving base — inverse dynamics with the arm held still.
// Compiled without NDEBUG (see lib/CMakeLists.txt): Debian's Simbody is built that way.

#include "gravcomp/simbody/harness.hpp"

#include <cmath>

#include "simbody_model.hpp"

namespace gravcomp::simbody {

struct SimbodyArm::Impl {
  detail::SimbodyModel model;
  SimTK::State state;
  SimTK::Vector generalized;  // reused by gravityCompensation()

  void realize(double t) {
    try {
      state.setTime(t);
      model.system.realize(state, SimTK::Stage::Time);
      model.system.prescribe(state);
      model.system.realize(state, SimTK::Stage::Acceleration);
    } catch (const std::exception& e) {
      model.fail("Simbody cannot compute the state at t = " + std::to_string(t) + " s: " + detail::firstWords(e));
    }
  }

  void setPositions(const Eigen::VectorXd& q) {
    for (std::size_t i = 0; i < model.chain.size(); ++i) model.chain[i].setOneQ(state, 0, q[static_cast<Eigen::Index>(i)]);
  }
};

SimbodyArm::SimbodyArm(const std::string& urdf_path, const BaseTrajectory& motion, const HarnessOptions& options)
    : SimbodyArm(detail::SimbodyModel::read(urdf_path), motion, options) {}

SimbodyArm::SimbodyArm(const UrdfDocument& urdf, const BaseTrajectory& motion, const HarnessOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->model.build(urdf, motion, options, options.gravity);
  try {
    impl_->state = impl_->model.system.realizeTopology();
    impl_->model.system.realizeModel(impl_->state);
    // Lock the chain at u = 0: every udot is then prescribed, so realize(Acceleration) works
    // even for massless links, and the residual at the chain's mobilities is the hold torque.
    for (auto& mobod : impl_->model.chain) mobod.lockAt(impl_->state, 0.0, SimTK::Motion::Velocity);
  } catch (const std::exception& e) {
    impl_->model.fail(std::string("Simbody cannot build it: ") + detail::firstWords(e));
  }
}
SimbodyArm::~SimbodyArm() = default;
SimbodyArm::SimbodyArm(SimbodyArm&&) noexcept = default;
SimbodyArm& SimbodyArm::operator=(SimbodyArm&&) noexcept = default;

int SimbodyArm::jointCount() const { return static_cast<int>(impl_->model.chain.size()); }
const std::vector<std::string>& SimbodyArm::jointNames() const { return impl_->model.names; }

Eigen::VectorXd SimbodyArm::holdTorque(double t, const Eigen::VectorXd& q) {
  if (q.size() != jointCount())
    throw HarnessError("harness: " + std::to_string(q.size()) + " joint positions for a chain of " +
                       std::to_string(jointCount()) + " joints");
  if (!q.allFinite() || !std::isfinite(t)) throw HarnessError("harness: non-finite time or joint position");
  SimTK::State& s = impl_->state;
  impl_->setPositions(q);
  impl_->realize(t);
  SimTK::Vector udot = s.getUDot();
  for (const auto& mobod : impl_->model.chain) udot[mobod.getFirstUIndex(s)] = 0;
  SimTK::Vector residual;
  impl_->model.matter.calcResidualForceIgnoringConstraints(s, SimTK::Vector(), impl_->model.gravity.getBodyForces(s), udot,
                                                          residual);
  Eigen::VectorXd tau(jointCount());
  for (int i = 0; i < jointCount(); ++i) tau[i] = residual[impl_->model.chain[static_cast<std::size_t>(i)].getFirstUIndex(s)];
  return tau;
}

void SimbodyArm::gravityCompensation(double t, const Eigen::VectorXd& q, Eigen::VectorXd& tau) {
  if (q.size() != jointCount() || tau.size() != jointCount())
    throw HarnessError("harness: gravityCompensation needs " + std::to_string(jointCount()) + " joint positions and torques");
  SimTK::State& s = impl_->state;
  impl_->setPositions(q);
  try {
    s.setTime(t);
    impl_->model.system.realize(s, SimTK::Stage::Time);
    impl_->model.system.prescribe(s);
    impl_->model.system.realize(s, SimTK::Stage::Position);
    impl_->model.matter.multiplyBySystemJacobianTranspose(s, impl_->model.gravity.getBodyForces(s), impl_->generalized);
  } catch (const std::exception& e) {
    impl_->model.fail("Simbody cannot compute the gravity torques at t = " + std::to_string(t) + " s: " + detail::firstWords(e));
  }
  for (int i = 0; i < jointCount(); ++i)
    tau[i] = -impl_->generalized[impl_->model.chain[static_cast<std::size_t>(i)].getFirstUIndex(s)];
}

SensorReading SimbodyArm::sensor(double t, const SensorMount& mount) {
  impl_->realize(t);
  return impl_->model.sensor(impl_->state, mount);
}

BaseState SimbodyArm::base(double t) {
  impl_->realize(t);
  return impl_->model.baseState(impl_->state);
}

}  // namespace gravcomp::simbody
