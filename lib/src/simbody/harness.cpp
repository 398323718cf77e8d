// SimbodyArm: a URDF tree as a Simbody multibody on a prescribed moving base.
// Compiled without NDEBUG (see lib/CMakeLists.txt): Debian's Simbody is built that way.

#include "gravcomp/simbody/harness.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Simbody.h>

#include "../urdf_parse.hpp"
#include "gravcomp/urdf.hpp"

namespace gravcomp::sim {
namespace {

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Matrix3d toEigen(const SimTK::Rotation& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

SimTK::Transform toSimTK(const urdf::Pose& pose) {
  const SimTK::Quaternion q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);  // normalizes
  return SimTK::Transform(SimTK::Rotation(q), SimTK::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

// Prescribes a mobilizer's q's (one Signal each) as functions of time; u = qdot for Pin,
// Slider and Translation.
class SignalMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit SignalMotion(std::vector<Signal> signals) : signals_(std::move(signals)) {}
  Implementation* clone() const override { return new SignalMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    for (int k = 0; k < nq; ++k) q[k] = signals_[k].value(s.getTime());
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    for (int k = 0; k < nq; ++k) qdot[k] = signals_[k].rate(s.getTime());
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qdotdot) const override {
    for (int k = 0; k < nq; ++k) qdotdot[k] = signals_[k].acceleration(s.getTime());
  }

 private:
  std::vector<Signal> signals_;
};

bool isMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

// Simbody's exception texts span several lines; messages here are one line.
std::string firstWords(const std::exception& e) {
  std::string text = e.what();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text.substr(0, 300);
}

int movableJointsAbove(urdf::LinkConstSharedPtr link) {
  int count = 0;
  for (; link && link->parent_joint; link = link->getParent()) count += isMovable(*link->parent_joint) ? 1 : 0;
  return count;
}

}  // namespace

struct SimbodyArm::Impl {
  std::string source;
  BaseMotion motion;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity;
  SimTK::MobilizedBody base;
  std::vector<SimTK::MobilizedBody> chain;
  std::vector<std::string> names;
  SimTK::State state;
  SimTK::Vector generalized;  // reused by gravityCompensation()
  double gravity_magnitude = 9.81;

  [[noreturn]] void fail(const std::string& what) const { throw HarnessError("harness: URDF " + source + ": " + what); }

  // Ground -> translation carrier -> one Pin per rotation stage -> the base body.
  void buildBase() {
    const SimTK::Body::Rigid massless(SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0)));
    SimTK::MobilizedBody::Translation carrier(matter.Ground(), SimTK::Transform(), massless, SimTK::Transform());
    SimTK::Motion::Custom(carrier, new SignalMotion({motion.translation[0], motion.translation[1], motion.translation[2]}));
    SimTK::MobilizedBody parent = carrier;
    for (const RotationStage& stage : motion.rotations) {
      if (!stage.axis.allFinite() || stage.axis.norm() < 1e-12 || !stage.pivot.allFinite())
        throw HarnessError("harness: a rotation stage has a zero or non-finite axis or pivot");
      const SimTK::Transform frame(SimTK::Rotation(SimTK::UnitVec3(toSimTK(stage.axis)), SimTK::ZAxis), toSimTK(stage.pivot));
      SimTK::MobilizedBody::Pin pin(parent, frame, massless, frame);
      SimTK::Motion::Custom(pin, new SignalMotion({stage.angle}));
      parent = pin;
    }
    base = parent;
  }

  SimTK::MassProperties massProperties(const urdf::Link& link) const {
    if (!link.inertial) return SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0));
    const urdf::Inertial& in = *link.inertial;
    if (!std::isfinite(in.mass) || in.mass < 0) fail("link '" + link.name + "' has a negative or non-finite mass");
    const SimTK::Transform frame = toSimTK(in.origin);
    const SimTK::Mat33 about_com_inertial(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
    if (!about_com_inertial.isFinite()) fail("link '" + link.name + "' has a non-finite inertia");
    const SimTK::Mat33 about_com = frame.R() * about_com_inertial * ~frame.R();
    try {
      const SimTK::Inertia about_origin = SimTK::Inertia(about_com).shiftFromMassCenter(frame.p(), in.mass);
      return SimTK::MassProperties(in.mass, frame.p(), about_origin);
    } catch (const std::exception& e) {
      fail("Simbody rejects the inertia of link '" + link.name + "' (" + firstWords(e) + ")");
    }
  }

  // The movable joints the chain consists of: those on the root-to-tip path.
  std::set<std::string> chainJoints(const urdf::ModelInterface& model, const std::string& tip_name) const {
    urdf::LinkConstSharedPtr tip;
    if (!tip_name.empty()) {
      tip = model.getLink(tip_name);
      if (!tip) fail("it has no link named '" + tip_name + "' (asked for as the tip)");
    } else {
      int most = 0;
      for (const auto& [name, joint] : model.joints_) {
        if (!isMovable(*joint)) continue;
        const auto child = model.getLink(joint->child_link_name);
        if (movableJointsAbove(child) > most) most = movableJointsAbove(child), tip = child;
      }
      if (!tip) fail("it has no movable joint");
    }
    std::set<std::string> on_path;
    for (auto link = tip; link && link->parent_joint; link = link->getParent())
      if (isMovable(*link->parent_joint)) on_path.insert(link->parent_joint->name);
    if (tip_name.empty())
      for (const auto& [name, joint] : model.joints_)
        if (isMovable(*joint) && !on_path.count(name)) fail("it has more than one movable branch; name the tip link");
    if (on_path.empty()) fail("there is no movable joint between the root and the tip");
    return on_path;
  }

  // Adds `link`'s children below `parent`, depth first; chain joints become Pin or Slider.
  void addChildren(const urdf::Link& link, SimTK::MobilizedBody& parent, const std::set<std::string>& on_path,
                   std::map<std::string, SimTK::MobilizedBody>& chain_bodies) {
    for (std::size_t c = 0; c < link.child_links.size(); ++c) {
      const urdf::Link& child = *link.child_links[c];
      const urdf::Joint& joint = *link.child_joints[c];
      const SimTK::Body::Rigid body(massProperties(child));
      const SimTK::Transform origin = toSimTK(joint.parent_to_joint_origin_transform);
      SimTK::MobilizedBody mobod;
      if (on_path.count(joint.name)) {
        const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-12) fail("joint '" + joint.name + "' has a zero axis");
        const bool slides = joint.type == urdf::Joint::PRISMATIC;
        // A Pin turns about z of its frames, a Slider moves along x: point that axis along the joint's.
        const SimTK::Rotation align = slides ? SimTK::Rotation(SimTK::UnitVec3(toSimTK(axis)), SimTK::XAxis)
                                             : SimTK::Rotation(SimTK::UnitVec3(toSimTK(axis)), SimTK::ZAxis);
        const SimTK::Transform inboard = origin * SimTK::Transform(align), outboard(align);
        if (slides)
          mobod = SimTK::MobilizedBody::Slider(parent, inboard, body, outboard);
        else
          mobod = SimTK::MobilizedBody::Pin(parent, inboard, body, outboard);
        chain_bodies[joint.name] = mobod;
      } else {  // fixed, or movable but off the chain: rigid at its zero position
        mobod = SimTK::MobilizedBody::Weld(parent, origin, body, SimTK::Transform());
      }
      addChildren(child, mobod, on_path, chain_bodies);
    }
  }

  void build(const std::string& urdf_path, const HarnessOptions& options) {
    if (!std::isfinite(options.gravity) || options.gravity < 0)
      throw HarnessError("harness: gravity must be a finite, non-negative magnitude in m/s^2");
    gravity_magnitude = options.gravity;
    source = "'" + urdf_path + "'";
    urdf::ModelInterfaceSharedPtr model;
    try {
      model = detail::parseUrdfQuietly(detail::readUrdfFile(urdf_path), source);
    } catch (const UrdfError& e) {
      throw HarnessError(std::string("harness: ") + e.what());
    }
    const urdf::LinkConstSharedPtr root = model->getRoot();
    if (!root) fail("it has no root link");
    for (const auto& [name, joint] : model->joints_)
      if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR || joint->type == urdf::Joint::UNKNOWN)
        fail("joint '" + name + "' is floating, planar or of unknown type; the harness needs a fixed-base chain");
    buildBase();
    const std::set<std::string> on_path = chainJoints(*model, options.tip);
    std::map<std::string, SimTK::MobilizedBody> chain_bodies;
    addChildren(*root, base, on_path, chain_bodies);
    // Root to tip order: walk up from the deepest chain joint.
    std::vector<std::string> order;
    for (const auto& name : on_path) {
      int depth = movableJointsAbove(model->getLink(model->getJoint(name)->child_link_name));
      order.resize(std::max<std::size_t>(order.size(), static_cast<std::size_t>(depth)));
      order[static_cast<std::size_t>(depth - 1)] = name;
    }
    for (const auto& name : order) {
      names.push_back(name);
      chain.push_back(chain_bodies.at(name));
    }
    gravity = SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(0, 0, -1), gravity_magnitude);
    try {
      state = system.realizeTopology();
      system.realizeModel(state);
      // Lock the chain at u = 0: every udot is then prescribed, so realize(Acceleration) works
      // even for massless links, and the residual at the chain's mobilities is the hold torque.
      for (auto& mobod : chain) mobod.lockAt(state, 0.0, SimTK::Motion::Velocity);
    } catch (const std::exception& e) {
      fail(std::string("Simbody cannot build it: ") + firstWords(e));
    }
  }

  void realize(double t) {
    state.setTime(t);
    system.realize(state, SimTK::Stage::Time);
    system.prescribe(state);
    system.realize(state, SimTK::Stage::Acceleration);
  }
};

SimbodyArm::SimbodyArm(const std::string& urdf_path, const BaseMotion& motion, const HarnessOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->motion = motion;
  impl_->build(urdf_path, options);
}
SimbodyArm::~SimbodyArm() = default;
SimbodyArm::SimbodyArm(SimbodyArm&&) noexcept = default;
SimbodyArm& SimbodyArm::operator=(SimbodyArm&&) noexcept = default;

int SimbodyArm::jointCount() const { return static_cast<int>(impl_->chain.size()); }
const std::vector<std::string>& SimbodyArm::jointNames() const { return impl_->names; }
const BaseMotion& SimbodyArm::motion() const { return impl_->motion; }

Eigen::VectorXd SimbodyArm::holdTorque(double t, const Eigen::VectorXd& q) {
  if (q.size() != jointCount())
    throw HarnessError("harness: " + std::to_string(q.size()) + " joint positions for a chain of " +
                       std::to_string(jointCount()) + " joints");
  if (!q.allFinite() || !std::isfinite(t)) throw HarnessError("harness: non-finite time or joint position");
  SimTK::State& s = impl_->state;
  for (int i = 0; i < jointCount(); ++i) impl_->chain[static_cast<std::size_t>(i)].setOneQ(s, 0, q[i]);
  impl_->realize(t);
  SimTK::Vector udot = s.getUDot();
  for (const auto& mobod : impl_->chain) udot[mobod.getFirstUIndex(s)] = 0;
  SimTK::Vector residual;
  impl_->matter.calcResidualForceIgnoringConstraints(s, SimTK::Vector(), impl_->gravity.getBodyForces(s), udot, residual);
  Eigen::VectorXd tau(jointCount());
  for (int i = 0; i < jointCount(); ++i) tau[i] = residual[impl_->chain[static_cast<std::size_t>(i)].getFirstUIndex(s)];
  return tau;
}

void SimbodyArm::gravityCompensation(double t, const Eigen::VectorXd& q, Eigen::VectorXd& tau) {
  if (q.size() != jointCount() || tau.size() != jointCount())
    throw HarnessError("harness: gravityCompensation needs " + std::to_string(jointCount()) + " joint positions and torques");
  SimTK::State& s = impl_->state;
  for (int i = 0; i < jointCount(); ++i) impl_->chain[static_cast<std::size_t>(i)].setOneQ(s, 0, q[i]);
  s.setTime(t);
  impl_->system.realize(s, SimTK::Stage::Time);
  impl_->system.prescribe(s);
  impl_->system.realize(s, SimTK::Stage::Position);
  impl_->matter.multiplyBySystemJacobianTranspose(s, impl_->gravity.getBodyForces(s), impl_->generalized);
  for (int i = 0; i < jointCount(); ++i)
    tau[i] = -impl_->generalized[impl_->chain[static_cast<std::size_t>(i)].getFirstUIndex(s)];
}

SensorReading SimbodyArm::sensor(double t, const SensorMount& mount) {
  impl_->realize(t);
  const SimTK::State& s = impl_->state;
  const Eigen::Matrix3d rotation_ground_base = toEigen(impl_->base.getBodyRotation(s));
  const Eigen::Matrix3d rotation_sensor_ground = (rotation_ground_base * mount.rotation).transpose();
  const Eigen::Vector3d acceleration = toEigen(impl_->base.findStationAccelerationInGround(s, toSimTK(mount.position)));
  const Eigen::Vector3d gravity(0.0, 0.0, -impl_->gravity_magnitude);
  SensorReading reading;
  reading.specific_force = rotation_sensor_ground * (acceleration - gravity);
  reading.angular_velocity = rotation_sensor_ground * toEigen(impl_->base.getBodyAngularVelocity(s));
  reading.angular_acceleration = rotation_sensor_ground * toEigen(impl_->base.getBodyAngularAcceleration(s));
  return reading;
}

BaseState SimbodyArm::base(double t) {
  impl_->realize(t);
  const SimTK::State& s = impl_->state;
  BaseState out;
  out.pose = Eigen::Isometry3d::Identity();
  out.pose.linear() = toEigen(impl_->base.getBodyRotation(s));
  out.pose.translation() = toEigen(impl_->base.getBodyOriginLocation(s));
  out.linear_velocity = toEigen(impl_->base.getBodyOriginVelocity(s));
  out.angular_velocity = toEigen(impl_->base.getBodyAngularVelocity(s));
  out.linear_acceleration = toEigen(impl_->base.getBodyOriginAcceleration(s));
  out.angular_acceleration = toEigen(impl_->base.getBodyAngularAcceleration(s));
  return out;
}

}  // namespace gravcomp::sim
