// SimbodyPlant: forward dynamics of the URDF arm with reflected rotor inertia on a moving base.
// Compiled without NDEBUG (see lib/CMakeLists.txt): Debian's Simbody is built that way.

#include "gravcomp/simbody/plant.hpp"

#include <cmath>

#include "simbody_model.hpp"

namespace gravcomp::simbody {
namespace {

// Adds the commanded torques and the joint friction as mobility forces.
// The joints' hard stops, as a real arm has: past a URDF limit, a stiff spring and damper push
// back. The spring is 50 times the joint's effort limit per rad or m (full torque presses 2 cm or
// 20 mrad into the stop), 10^4 where the URDF gives none; the damper is 10 % of it, per rad/s
// (a time constant of 0.1 s), acting while the joint is past the limit.
struct JointStops {
  Eigen::VectorXd lower, upper, stiffness, damping;
  double torque(Eigen::Index i, double q, double u) const {
    if (q < lower[i]) return stiffness[i] * (lower[i] - q) - damping[i] * u;
    if (q > upper[i]) return -stiffness[i] * (q - upper[i]) - damping[i] * u;
    return 0.0;
  }
};

class JointActuation : public SimTK::Force::Custom::Implementation {
 public:
  JointActuation(const std::vector<SimTK::MobilizedBody>& chain, const Eigen::VectorXd& command, const Eigen::VectorXd& external,
                 const Eigen::VectorXd& viscous, const Eigen::VectorXd& coulomb, const JointStops& stops)
      : chain_(chain), command_(command), external_(external), viscous_(viscous), coulomb_(coulomb), stops_(stops) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      const double q = chain_[i].getOneQ(s, 0), u = chain_[i].getOneU(s, 0);
      const auto k = static_cast<Eigen::Index>(i);
      const double friction = viscous_[k] * u + coulomb_[k] * std::tanh(u / 1e-3);
      chain_[i].applyOneMobilityForce(s, 0, command_[k] + external_[k] - friction + stops_.torque(k, q, u), mobility_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const std::vector<SimTK::MobilizedBody>& chain_;
  const Eigen::VectorXd& command_;  // owned by the plant, read at every force evaluation
  const Eigen::VectorXd& external_;
  const Eigen::VectorXd& viscous_;
  const Eigen::VectorXd& coulomb_;
  const JointStops& stops_;
};

Eigen::VectorXd orZeros(const Eigen::VectorXd& v, int n, const char* name) {
  if (v.size() == 0) return Eigen::VectorXd::Zero(n);
  if (v.size() != n) throw HarnessError(std::string("plant: ") + name + " needs " + std::to_string(n) + " values");
  if (!v.allFinite() || (v.array() < 0).any()) throw HarnessError(std::string("plant: ") + name + " must be finite and non-negative");
  return v;
}

}  // namespace

struct SimbodyPlant::Impl {
  detail::SimbodyModel model;
  std::vector<SimTK::MobilizedBody> rotors;
  Eigen::MatrixXd transmission;
  Eigen::VectorXd command, external, viscous, coulomb, max_torque;
  JointStops stops;
  Eigen::VectorXd q, qdot;
  std::unique_ptr<SimTK::Integrator> integrator;
  bool braked = false;

  void readBack() {
    const SimTK::State& s = integrator->getState();
    for (std::size_t i = 0; i < model.chain.size(); ++i) {
      q[static_cast<Eigen::Index>(i)] = model.chain[i].getOneQ(s, 0);
      qdot[static_cast<Eigen::Index>(i)] = model.chain[i].getOneU(s, 0);
    }
  }
};

void pushTorque(const std::vector<JointPush>& pushes, double t, Eigen::Ref<Eigen::VectorXd> torque) noexcept {
  torque.setZero();
  for (const JointPush& p : pushes)
    if (t >= p.start && t < p.start + p.duration && p.joint >= 0 && p.joint < torque.size()) torque[p.joint] += p.value;
}

SimbodyPlant::SimbodyPlant(const std::string& urdf_path, const BaseTrajectory& motion, const PlantOptions& options)
    : SimbodyPlant(detail::SimbodyModel::read(urdf_path), motion, options) {}

SimbodyPlant::SimbodyPlant(const UrdfDocument& urdf, const BaseTrajectory& motion, const PlantOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  p.model.build(urdf, motion, options, options.gravity);
  const int n = static_cast<int>(p.model.chain.size());
  p.viscous = orZeros(options.viscous, n, "viscous friction");
  p.coulomb = orZeros(options.coulomb, n, "Coulomb friction");
  p.max_torque = options.max_torque.size() ? orZeros(options.max_torque, n, "max torque")
                                           : Eigen::Map<const Eigen::VectorXd>(p.model.effort.data(), n);
  p.stops.lower = Eigen::Map<const Eigen::VectorXd>(p.model.lower.data(), n);
  p.stops.upper = Eigen::Map<const Eigen::VectorXd>(p.model.upper.data(), n);
  p.stops.stiffness = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) {
    const double effort = p.model.effort[static_cast<std::size_t>(i)];
    p.stops.stiffness[i] = std::isfinite(effort) && effort > 0 ? 50.0 * effort : 1e4;
  }
  p.stops.damping = 0.1 * p.stops.stiffness;
  p.command = Eigen::VectorXd::Zero(n);
  p.external = Eigen::VectorXd::Zero(n);
  p.q = Eigen::VectorXd::Zero(n);
  p.qdot = Eigen::VectorXd::Zero(n);
  p.transmission = options.transmission;
  if (p.transmission.size()) {
    if (p.transmission.cols() != n || options.rotor_inertia.size() != p.transmission.rows() || !p.transmission.allFinite())
      throw HarnessError("plant: the transmission must be motors x " + std::to_string(n) +
                         " and finite, with one rotor inertia per motor");
    const Eigen::VectorXd inertia = orZeros(options.rotor_inertia, static_cast<int>(p.transmission.rows()), "rotor inertia");
    for (Eigen::Index k = 0; k < p.transmission.rows(); ++k) {
      // A thin disc: axial inertia J, J/2 about the other axes (physical, as Simbody requires).
      const double j = inertia[k];
      const SimTK::Body::Rigid rotor(SimTK::MassProperties(0.1, SimTK::Vec3(0), SimTK::Inertia(j / 2, j / 2, j)));
      SimTK::MobilizedBody::Pin pin(p.model.base, SimTK::Transform(), rotor, SimTK::Transform());
      p.rotors.push_back(pin);
      // m_k - sum_j T_kj q_j = 0
      SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{pin.getMobilizedBodyIndex()};
      SimTK::Array_<SimTK::MobilizerQIndex> coordinates{SimTK::MobilizerQIndex(0)};
      std::vector<double> coefficients{1.0};
      for (int i = 0; i < n; ++i) {
        if (p.transmission(k, i) == 0.0) continue;
        bodies.push_back(p.model.chain[static_cast<std::size_t>(i)].getMobilizedBodyIndex());
        coordinates.push_back(SimTK::MobilizerQIndex(0));
        coefficients.push_back(-p.transmission(k, i));
      }
      coefficients.push_back(0.0);
      SimTK::Vector c(static_cast<int>(coefficients.size()));
      for (std::size_t m = 0; m < coefficients.size(); ++m) c[static_cast<int>(m)] = coefficients[m];
      SimTK::Constraint::CoordinateCoupler(p.model.matter, new SimTK::Function::Linear(c), bodies, coordinates);
    }
  }
  SimTK::Force::Custom(p.model.forces, new JointActuation(p.model.chain, p.command, p.external, p.viscous, p.coulomb, p.stops));
  try {
    SimTK::State s = p.model.system.realizeTopology();
    if (options.integrator == PlantOptions::Integrator::RungeKutta3) p.integrator = std::make_unique<SimTK::RungeKutta3Integrator>(p.model.system);
    else p.integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(p.model.system);
    p.integrator->setAccuracy(options.accuracy);
    p.integrator->setConstraintTolerance(1e-10);
    p.integrator->setAllowInterpolation(false);  // stop exactly at each tick: getState() is the advanced state
    p.integrator->initialize(s);
  } catch (const std::exception& e) {
    p.model.fail(std::string("Simbody cannot build the plant: ") + detail::firstWords(e));
  }
  reset(0.0, p.q, p.qdot);
}

SimbodyPlant::~SimbodyPlant() = default;

int SimbodyPlant::jointCount() const { return static_cast<int>(impl_->model.chain.size()); }
const std::vector<std::string>& SimbodyPlant::jointNames() const { return impl_->model.names; }

void SimbodyPlant::reset(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  Impl& p = *impl_;
  if (q.size() != jointCount() || qdot.size() != jointCount() || !q.allFinite() || !qdot.allFinite() || !std::isfinite(t))
    throw HarnessError("plant: reset needs " + std::to_string(jointCount()) + " finite positions and velocities");
  SimTK::State s = p.integrator->getState();
  for (const SimTK::MobilizedBody& joint : p.model.chain) joint.unlock(s);  // a reset releases the brakes
  p.braked = false;
  s.setTime(t);
  for (int i = 0; i < jointCount(); ++i) {
    p.model.chain[static_cast<std::size_t>(i)].setOneQ(s, 0, q[i]);
    p.model.chain[static_cast<std::size_t>(i)].setOneU(s, 0, qdot[i]);
  }
  if (p.transmission.size()) {
    const Eigen::VectorXd m = p.transmission * q, mdot = p.transmission * qdot;
    for (std::size_t k = 0; k < p.rotors.size(); ++k) {
      p.rotors[k].setOneQ(s, 0, m[static_cast<Eigen::Index>(k)]);
      p.rotors[k].setOneU(s, 0, mdot[static_cast<Eigen::Index>(k)]);
    }
  }
  p.integrator->initialize(s);
  p.readBack();
}

void SimbodyPlant::step(const Eigen::VectorXd& command, double dt) {
  Impl& p = *impl_;
  if (command.size() != jointCount()) throw HarnessError("plant: a command needs " + std::to_string(jointCount()) + " torques");
  if (!(dt > 0) || !std::isfinite(dt)) throw HarnessError("plant: the step must be a positive time");
  for (int i = 0; i < jointCount(); ++i) {
    const double wanted = std::isfinite(command[i]) && !p.braked ? command[i] : 0.0;  // a NaN command applies nothing
    p.command[i] = std::clamp(wanted, -p.max_torque[i], p.max_torque[i]);
  }
  // The command lives outside the State: drop the cached forces and tell the integrator the
  // dynamics changed discontinuously here.
  p.integrator->updAdvancedState().invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  p.integrator->reinitialize(SimTK::Stage::Dynamics, false);
  const double target = p.integrator->getTime() + dt;
  if (!(target > p.integrator->getTime())) throw HarnessError("plant: the step is below the clock's resolution at t = " + std::to_string(target) + " s");
  try {
    // The first stepTo() after initialize() only reports the start of the interval.
    for (int calls = 0; p.integrator->getTime() < target && calls < 100; ++calls) p.integrator->stepTo(target);
  } catch (const std::exception& e) {
    throw HarnessError("plant: Simbody's integrator failed before t = " + std::to_string(target) + " s: " + detail::firstWords(e));
  }
  if (p.integrator->getTime() < target) throw HarnessError("plant: the integrator could not reach t = " + std::to_string(target));
  p.readBack();
}

void SimbodyPlant::setBrakes(bool engaged) {
  Impl& p = *impl_;
  if (engaged == p.braked) return;
  // A lock is an Instance-stage change: the integrator starts again from the locked state.
  SimTK::State s = p.integrator->getState();
  for (const SimTK::MobilizedBody& joint : p.model.chain) {
    if (engaged) joint.lock(s, SimTK::Motion::Position);
    else joint.unlock(s);
  }
  try {
    p.model.system.realize(s, SimTK::Stage::Position);
    p.integrator->initialize(s);
  } catch (const std::exception& e) {
    throw HarnessError(std::string("plant: Simbody cannot ") + (engaged ? "engage" : "release") + " the brakes: " + detail::firstWords(e));
  }
  p.braked = engaged;
  p.readBack();
}

bool SimbodyPlant::brakesEngaged() const { return impl_->braked; }
const Eigen::VectorXd& SimbodyPlant::torqueLimits() const { return impl_->max_torque; }

double SimbodyPlant::time() const { return impl_->integrator->getState().getTime(); }
const Eigen::VectorXd& SimbodyPlant::positions() const { return impl_->q; }
const Eigen::VectorXd& SimbodyPlant::velocities() const { return impl_->qdot; }
const Eigen::VectorXd& SimbodyPlant::appliedTorque() const { return impl_->command; }

void SimbodyPlant::setExternalTorque(const Eigen::VectorXd& torque) {
  if (torque.size() != jointCount()) throw HarnessError("plant: an external torque needs " + std::to_string(jointCount()) + " values");
  if (!torque.allFinite()) throw HarnessError("plant: an external torque must be finite");
  impl_->external = torque;  // step() invalidates the cached forces
}

const Eigen::VectorXd& SimbodyPlant::externalTorque() const { return impl_->external; }

SensorReading SimbodyPlant::sensor(const SensorMount& mount) const {
  const SimTK::State& s = impl_->integrator->getState();
  impl_->model.system.realize(s, SimTK::Stage::Acceleration);
  return impl_->model.sensor(s, mount);
}

BaseState SimbodyPlant::base() const {
  const SimTK::State& s = impl_->integrator->getState();
  impl_->model.system.realize(s, SimTK::Stage::Acceleration);
  return impl_->model.baseState(s);
}

}  // namespace gravcomp::simbody
