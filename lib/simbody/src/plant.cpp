// SimbodyPlant: forward dynamics of the URDF arm with reflected rotor inertia on a moving base.
// Compiled without NDEBUG (see lib/CMakeLists.txt): Debian's Simbody is built that way.

#include "gravcomp/simbody/plant.hpp"

#include <cmath>

#include "cable_drive.hpp"
#include "payloads.hpp"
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
  // `command` is applied at the joints unless the cables carry it to the rotors (elastic).
  JointActuation(const std::vector<SimTK::MobilizedBody>& chain, const Eigen::VectorXd& command, bool at_joints, const Eigen::VectorXd& external,
                 const Eigen::VectorXd& viscous, const Eigen::VectorXd& coulomb, const JointStops& stops)
      : chain_(chain), command_(command), at_joints_(at_joints), external_(external), viscous_(viscous), coulomb_(coulomb), stops_(stops) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      const double q = chain_[i].getOneQ(s, 0), u = chain_[i].getOneU(s, 0);
      const auto k = static_cast<Eigen::Index>(i);
      const double friction = viscous_[k] * u + coulomb_[k] * std::tanh(u / 1e-3);
      const double drive = at_joints_ ? command_[k] : 0.0;
      chain_[i].applyOneMobilityForce(s, 0, drive + external_[k] - friction + stops_.torque(k, q, u), mobility_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const std::vector<SimTK::MobilizedBody>& chain_;
  const Eigen::VectorXd& command_;  // owned by the plant, read at every force evaluation
  bool at_joints_;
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

// m_k = sum_i ratio_i q_i as a Simbody constraint: the rotor turns exactly with its joints.
void coupleRigidly(detail::SimbodyModel& model, const SimTK::MobilizedBody& rotor, const Eigen::RowVectorXd& ratios) {
  SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{rotor.getMobilizedBodyIndex()};
  SimTK::Array_<SimTK::MobilizerQIndex> coordinates{SimTK::MobilizerQIndex(0)};
  std::vector<double> coefficients{1.0};
  for (Eigen::Index i = 0; i < ratios.size(); ++i) {
    if (ratios[i] == 0.0) continue;
    bodies.push_back(model.chain[static_cast<std::size_t>(i)].getMobilizedBodyIndex());
    coordinates.push_back(SimTK::MobilizerQIndex(0));
    coefficients.push_back(-ratios[i]);
  }
  coefficients.push_back(0.0);
  SimTK::Vector c(static_cast<int>(coefficients.size()));
  for (std::size_t m = 0; m < coefficients.size(); ++m) c[static_cast<int>(m)] = coefficients[m];
  SimTK::Constraint::CoordinateCoupler(model.matter, new SimTK::Function::Linear(c), bodies,
                                       coordinates);
}

// A rotor of axial inertia `inertia` on a Pin on the base. A thin disc: J/2 about the other
// axes (physical, as Simbody requires).
SimTK::MobilizedBody::Pin addRotor(detail::SimbodyModel& model, double inertia) {
  const SimTK::Body::Rigid rotor(SimTK::MassProperties(0.1, SimTK::Vec3(0), SimTK::Inertia(inertia / 2, inertia / 2, inertia)));
  return SimTK::MobilizedBody::Pin(model.base, SimTK::Transform(), rotor, SimTK::Transform());
}

Eigen::VectorXd perMotor(const Eigen::VectorXd& v, Eigen::Index motors, const char* name, bool required) {
  if (v.size() == 0 && !required) return Eigen::VectorXd::Zero(motors);
  if (v.size() != motors)
    throw HarnessError(std::string("plant: the elastic cables need ") + name + " for each of the " + std::to_string(motors) + " motors");
  if (!v.allFinite() || (v.array() < 0).any()) throw HarnessError(std::string("plant: ") + name + " must be finite and non-negative");
  return v;
}

}  // namespace

struct SimbodyPlant::Impl {
  detail::SimbodyModel model;
  std::vector<SimTK::MobilizedBody> rotors;
  Eigen::MatrixXd transmission;
  PlantOptions::CableModel cable_model = PlantOptions::CableModel::Rigid;
  detail::CableDrive cables;  // elastic only
  int encoder_counts = 0;
  Eigen::MatrixXd sensed_from_rotor;  // T^-1 (elastic) or T's pseudo-inverse (rigid), computed once
  Eigen::VectorXd command, external, viscous, coulomb, max_torque;
  JointStops stops;
  Eigen::VectorXd q, qdot, sensed_q, sensed_qdot, rotor_q;
  std::vector<SimTK::MobilizedBody> tool_rotor;  // none or one
  double tool_ratio = 0.0;
  int tool_joint = -1;
  detail::Payloads payloads;  // tool changes
  std::unique_ptr<SimTK::Integrator> integrator;
  bool braked = false;

  bool elastic() const { return cable_model == PlantOptions::CableModel::Elastic; }
  void configureCables(const PlantOptions& options);
  void addToolCables(const ToolCables& tool);

  void readBack() {
    const SimTK::State& s = integrator->getState();
    for (std::size_t i = 0; i < model.chain.size(); ++i) {
      q[static_cast<Eigen::Index>(i)] = model.chain[i].getOneQ(s, 0);
      qdot[static_cast<Eigen::Index>(i)] = model.chain[i].getOneU(s, 0);
    }
    if (transmission.size() == 0) {
      sensed_q = q;
      sensed_qdot = qdot;
      return;
    }
    Eigen::VectorXd rotor_u(transmission.rows());
    for (std::size_t k = 0; k < static_cast<std::size_t>(transmission.rows()); ++k) {
      rotor_q[static_cast<Eigen::Index>(k)] = rotors[k].getOneQ(s, 0);
      rotor_u[static_cast<Eigen::Index>(k)] = rotors[k].getOneU(s, 0);
    }
    if (!elastic() && encoder_counts == 0) {
      sensed_q = q;  // exact, and no rounding from T^-1 T
      sensed_qdot = qdot;
      return;
    }
    Eigen::VectorXd counted = rotor_q;
    if (encoder_counts > 0) {
      const double count = 2.0 * M_PI / encoder_counts;
      for (Eigen::Index k = 0; k < counted.size(); ++k) counted[k] = std::round(counted[k] / count) * count;
    }
    sensed_q = sensed_from_rotor * counted;
    sensed_qdot = sensed_from_rotor * rotor_u;
  }

  void restart(SimTK::State& s, const char* what) {
    try {
      model.system.realize(s, SimTK::Stage::Position);
      integrator->initialize(s);
    } catch (const std::exception& e) {
      throw HarnessError(std::string("plant: Simbody cannot ") + what + ": " + detail::firstWords(e));
    }
  }
};

void SimbodyPlant::Impl::configureCables(const PlantOptions& options) {
  Impl& p = *this;
  const Eigen::Index motors = p.transmission.rows();
  if (motors != p.transmission.cols())
    throw HarnessError("plant: elastic cables need as many motors as joints (a square transmission)");
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(p.transmission);
  if (!lu.isInvertible()) throw HarnessError("plant: elastic cables need an invertible transmission (the joints are sensed through T^-1)");
  detail::CableDrive& c = p.cables;
  c.t = p.transmission;
  c.t_inverse = lu.inverse();
  c.stiffness = perMotor(options.cable_stiffness, motors, "a cable stiffness", true);
  if ((c.stiffness.array() <= 0).any()) throw HarnessError("plant: each cable stiffness must be positive");
  c.damping = perMotor(options.cable_damping, motors, "a cable damping", false);
  c.stiction = perMotor(options.stiction, motors, "a stiction", false);
  c.coulomb = perMotor(options.rotor_coulomb, motors, "a rotor Coulomb friction", false);
  c.motor_torque = Eigen::VectorXd::Zero(motors);
  c.slide = Eigen::VectorXd::Zero(motors);
  c.stuck.assign(static_cast<std::size_t>(motors), false);
}

// The tool motors' rotors turn rigidly with the joint; their cables' friction is the joint's.
void SimbodyPlant::Impl::addToolCables(const ToolCables& tool) {
  Impl& p = *this;
  const int n = static_cast<int>(p.model.chain.size());
  if (tool.joint >= n) throw HarnessError("plant: the tool cables drag joint " + std::to_string(tool.joint + 1) + " of " + std::to_string(n));
  const double values[] = {tool.rotor_inertia, tool.ratio, tool.coulomb, tool.viscous};
  for (double v : values)
    if (!std::isfinite(v) || v < 0) throw HarnessError("plant: the tool cables' values must be finite and non-negative");
  if (tool.rotor_inertia > 0 && tool.ratio > 0) {
    Eigen::RowVectorXd ratios = Eigen::RowVectorXd::Zero(n);
    ratios[tool.joint] = tool.ratio;
    p.tool_rotor.push_back(addRotor(p.model, tool.rotor_inertia));
    coupleRigidly(p.model, p.tool_rotor.back(), ratios);
    p.tool_ratio = tool.ratio;
    p.tool_joint = tool.joint;
  }
  p.viscous[tool.joint] += tool.viscous;
  p.coulomb[tool.joint] += tool.coulomb;
}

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
  p.q = p.sensed_q = Eigen::VectorXd::Zero(n);
  p.qdot = p.sensed_qdot = Eigen::VectorXd::Zero(n);
  p.transmission = options.transmission;
  p.cable_model = options.cable_model;
  if (options.encoder_counts < 0) throw HarnessError("plant: the encoder counts per turn must be 0 (exact) or positive");
  p.encoder_counts = options.encoder_counts;
  if (p.transmission.size()) {
    if (p.transmission.cols() != n || options.rotor_inertia.size() != p.transmission.rows() || !p.transmission.allFinite())
      throw HarnessError("plant: the transmission must be motors x " + std::to_string(n) +
                         " and finite, with one rotor inertia per motor");
    const Eigen::VectorXd inertia = orZeros(options.rotor_inertia, static_cast<int>(p.transmission.rows()), "rotor inertia");
    for (Eigen::Index k = 0; k < p.transmission.rows(); ++k) {
      p.rotors.push_back(addRotor(p.model, inertia[k]));
      if (!p.elastic()) coupleRigidly(p.model, p.rotors.back(), p.transmission.row(k));
    }
    p.rotor_q = Eigen::VectorXd::Zero(p.transmission.rows());
  } else if (p.elastic()) {
    throw HarnessError("plant: elastic cables need rotors (a transmission and the rotor inertias)");
  } else if (options.encoder_counts > 0) {
    throw HarnessError("plant: encoders count rotor turns, and this plant has no rotors");
  }
  if (p.elastic()) p.configureCables(options);
  if (p.transmission.size())
    p.sensed_from_rotor = p.elastic() ? p.cables.t_inverse : Eigen::MatrixXd(p.transmission.completeOrthogonalDecomposition().pseudoInverse());
  if (options.tool_cables.joint >= 0) p.addToolCables(options.tool_cables);
  p.payloads.build(p.model, options.attachments);
  SimTK::Force::Custom(p.model.forces, new JointActuation(p.model.chain, p.command, !p.elastic(), p.external, p.viscous, p.coulomb, p.stops));
  if (p.elastic()) SimTK::Force::Custom(p.model.forces, new detail::CableForce(p.rotors, p.model.chain, p.cables));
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
    // Elastic too: the cables start unstretched.
    const Eigen::VectorXd m = p.transmission * q, mdot = p.transmission * qdot;
    for (std::size_t k = 0; k < p.rotors.size(); ++k) {
      p.rotors[k].unlock(s);
      p.rotors[k].setOneQ(s, 0, m[static_cast<Eigen::Index>(k)]);
      p.rotors[k].setOneU(s, 0, mdot[static_cast<Eigen::Index>(k)]);
    }
  }
  for (const SimTK::MobilizedBody& rotor : p.tool_rotor) {
    rotor.setOneQ(s, 0, p.tool_ratio * q[p.tool_joint]);
    rotor.setOneU(s, 0, p.tool_ratio * qdot[p.tool_joint]);
  }
  if (p.elastic()) {
    // A rotor that can stick starts stuck when it starts at rest.
    for (std::size_t k = 0; k < p.rotors.size(); ++k) {
      const auto m = static_cast<Eigen::Index>(k);
      p.cables.stuck[k] = p.cables.sticks(m) && p.rotors[k].getOneU(s, 0) == 0.0;
      if (p.cables.stuck[k]) p.rotors[k].lock(s, SimTK::Motion::Position);
      const double u = p.rotors[k].getOneU(s, 0);
      p.cables.slide[m] = p.cables.stuck[k] ? 0.0 : (u > 0 ? 1.0 : (u < 0 ? -1.0 : 0.0));
    }
  }
  p.payloads.place(p.model, s, t);
  p.restart(s, "start from this state");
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
  bool restarted = false;
  if (p.payloads.due(p.integrator->getTime())) {
    SimTK::State s = p.integrator->getState();
    p.payloads.update(p.model, s, s.getTime());
    p.restart(s, "attach or detach a payload");
    restarted = true;
  }
  if (p.elastic()) {
    p.cables.motor_torque.noalias() = p.cables.t_inverse.transpose() * p.command;  // the RAVEN's T^-T
    if (!p.braked) {
      SimTK::State s = p.integrator->getState();
      if (detail::releaseOverloadedRotors(p.model.matter, p.rotors, p.cables, s)) {
        p.restart(s, "release a stuck rotor");
        restarted = true;
      }
    }
  }
  if (!restarted) p.integrator->reinitialize(SimTK::Stage::Dynamics, false);
  const double target = p.integrator->getTime() + dt;
  if (!(target > p.integrator->getTime())) throw HarnessError("plant: the step is below the clock's resolution at t = " + std::to_string(target) + " s");
  try {
    // The first stepTo() after initialize() only reports the start of the interval.
    for (int calls = 0; p.integrator->getTime() < target && calls < 100; ++calls) p.integrator->stepTo(target);
  } catch (const std::exception& e) {
    throw HarnessError("plant: Simbody's integrator failed before t = " + std::to_string(target) + " s: " + detail::firstWords(e));
  }
  if (p.integrator->getTime() < target) throw HarnessError("plant: the integrator could not reach t = " + std::to_string(target));
  if (p.elastic() && !p.braked) {
    SimTK::State s = p.integrator->getState();
    if (detail::stickStoppedRotors(p.rotors, p.cables, s)) p.restart(s, "stick a rotor");
  }
  p.readBack();
}

void SimbodyPlant::setBrakes(bool engaged) {
  Impl& p = *impl_;
  if (engaged == p.braked) return;
  // A lock is an Instance-stage change: the integrator starts again from the locked state.
  // Elastic: a real cable-driven arm's brakes are on its motors; these hold the rotors as well.
  SimTK::State s = p.integrator->getState();
  for (const SimTK::MobilizedBody& joint : p.model.chain) {
    if (engaged) joint.lock(s, SimTK::Motion::Position);
    else joint.unlock(s);
  }
  if (p.elastic())
    for (std::size_t k = 0; k < p.rotors.size(); ++k) {
      if (engaged) p.rotors[k].lock(s, SimTK::Motion::Position);
      else if (!p.cables.stuck[k]) p.rotors[k].unlock(s);
      if (engaged) p.cables.slide[static_cast<Eigen::Index>(k)] = 0.0;
    }
  p.restart(s, engaged ? "engage the brakes" : "release the brakes");
  p.braked = engaged;
  p.readBack();
}

bool SimbodyPlant::brakesEngaged() const { return impl_->braked; }
const Eigen::VectorXd& SimbodyPlant::torqueLimits() const { return impl_->max_torque; }

double SimbodyPlant::time() const { return impl_->integrator->getState().getTime(); }
const Eigen::VectorXd& SimbodyPlant::positions() const { return impl_->q; }
const Eigen::VectorXd& SimbodyPlant::velocities() const { return impl_->qdot; }
const Eigen::VectorXd& SimbodyPlant::appliedTorque() const { return impl_->command; }
const Eigen::VectorXd& SimbodyPlant::sensedPositions() const { return impl_->sensed_q; }
const Eigen::VectorXd& SimbodyPlant::sensedVelocities() const { return impl_->sensed_qdot; }
const Eigen::VectorXd& SimbodyPlant::rotorPositions() const { return impl_->rotor_q; }
bool SimbodyPlant::rotorStuck(int motor) const {
  const Impl& p = *impl_;
  return p.elastic() && motor >= 0 && motor < static_cast<int>(p.cables.stuck.size()) && p.cables.stuck[static_cast<std::size_t>(motor)];
}
PlantOptions::CableModel SimbodyPlant::cableModel() const { return impl_->cable_model; }
const std::vector<Attachment>& SimbodyPlant::attachments() const { return impl_->payloads.list(); }
bool SimbodyPlant::attached(std::size_t k) const { return impl_->payloads.attached(k); }
int SimbodyPlant::attachmentJoint(std::size_t k) const { return impl_->payloads.joint(k); }

Eigen::VectorXd SimbodyPlant::attachedHoldTorque() const {
  const SimTK::State& s = impl_->integrator->getState();
  impl_->model.system.realize(s, SimTK::Stage::Acceleration);
  return impl_->payloads.holdTorque(impl_->model, s);
}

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
