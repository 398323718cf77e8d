// A URDF tree as a Simbody multibody on a prescribed moving base.
// Compiled without NDEBUG (see lib/CMakeLists.txt): Debian's Simbody is built that way.

#include "simbody_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "../urdf_parse.hpp"
#include "gravcomp/urdf.hpp"

namespace gravcomp::sim::detail {

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Matrix3d toEigen(const SimTK::Rotation& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

std::string firstWords(const std::exception& e) {
  std::string text = e.what();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text.substr(0, 300);
}

namespace {

SimTK::Transform toSimTK(const urdf::Pose& pose) {
  const SimTK::Quaternion q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);  // normalizes
  return SimTK::Transform(SimTK::Rotation(q), SimTK::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

// Prescribes a mobilizer's q's (one Signal each) as functions of time; u = qdot for Pin and
// Translation.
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

int movableJointsAbove(urdf::LinkConstSharedPtr link) {
  int count = 0;
  for (; link && link->parent_joint; link = link->getParent()) count += isMovable(*link->parent_joint) ? 1 : 0;
  return count;
}

}  // namespace

void SimbodyModel::fail(const std::string& what) const { throw HarnessError("harness: URDF " + source + ": " + what); }

// Ground -> translation carrier -> one Pin per rotation stage -> the base body.
void SimbodyModel::buildBase() {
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

SimTK::MassProperties SimbodyModel::massProperties(const urdf::Link& link) const {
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

// The movable joints the chain consists of, root to tip: those on the root-to-tip path.
std::vector<std::string> SimbodyModel::chainJoints(const urdf::ModelInterface& model, const std::string& tip_name) const {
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
  std::vector<std::string> path;
  for (auto link = tip; link && link->parent_joint; link = link->getParent())
    if (isMovable(*link->parent_joint)) path.push_back(link->parent_joint->name);
  std::reverse(path.begin(), path.end());
  if (tip_name.empty())
    for (const auto& [name, joint] : model.joints_)
      if (isMovable(*joint) && std::find(path.begin(), path.end(), name) == path.end())
        fail("it has more than one movable branch; name the tip link");
  if (path.empty()) fail("there is no movable joint between the root and the tip");
  return path;
}

// Adds `link`'s children below `parent`, depth first; chain joints become Pin or Slider.
void SimbodyModel::addChildren(const urdf::Link& link, SimTK::MobilizedBody& parent, const std::vector<std::string>& on_path) {
  for (std::size_t c = 0; c < link.child_links.size(); ++c) {
    const urdf::Link& child = *link.child_links[c];
    const urdf::Joint& joint = *link.child_joints[c];
    const SimTK::Body::Rigid body(massProperties(child));
    const SimTK::Transform origin = toSimTK(joint.parent_to_joint_origin_transform);
    SimTK::MobilizedBody mobod;
    const auto position = std::find(on_path.begin(), on_path.end(), joint.name);
    if (position != on_path.end()) {
      const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
      if (!axis.allFinite() || axis.norm() < 1e-12) fail("joint '" + joint.name + "' has a zero axis");
      const bool prismatic = joint.type == urdf::Joint::PRISMATIC;
      // A Pin turns about z of its frames, a Slider moves along x: point that axis along the joint's.
      const SimTK::Rotation align = prismatic ? SimTK::Rotation(SimTK::UnitVec3(toSimTK(axis)), SimTK::XAxis)
                                              : SimTK::Rotation(SimTK::UnitVec3(toSimTK(axis)), SimTK::ZAxis);
      const SimTK::Transform inboard = origin * SimTK::Transform(align), outboard(align);
      if (prismatic)
        mobod = SimTK::MobilizedBody::Slider(parent, inboard, body, outboard);
      else
        mobod = SimTK::MobilizedBody::Pin(parent, inboard, body, outboard);
      const auto index = static_cast<std::size_t>(position - on_path.begin());
      chain[index] = mobod;
      slides[index] = prismatic;
    } else {  // fixed, or movable but off the chain: rigid at its zero position
      mobod = SimTK::MobilizedBody::Weld(parent, origin, body, SimTK::Transform());
    }
    addChildren(child, mobod, on_path);
  }
}

void SimbodyModel::build(const std::string& urdf_path, const BaseMotion& base_motion, const std::string& tip, double g) {
  if (!std::isfinite(g) || g < 0) throw HarnessError("harness: gravity must be a finite, non-negative magnitude in m/s^2");
  gravity_magnitude = g;
  motion = base_motion;
  source = "'" + urdf_path + "'";
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = gravcomp::detail::parseUrdfQuietly(gravcomp::detail::readUrdfFile(urdf_path), source);
  } catch (const UrdfError& e) {
    throw HarnessError(std::string("harness: ") + e.what());
  }
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail("it has no root link");
  for (const auto& [name, joint] : model->joints_)
    if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR || joint->type == urdf::Joint::UNKNOWN)
      fail("joint '" + name + "' is floating, planar or of unknown type; the harness needs a fixed-base chain");
  buildBase();
  names = chainJoints(*model, tip);
  chain.assign(names.size(), SimTK::MobilizedBody());
  slides.assign(names.size(), false);
  addChildren(*root, base, names);
  gravity = SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(0, 0, -1), gravity_magnitude);
}

SensorReading SimbodyModel::sensor(const SimTK::State& s, const SensorMount& mount) const {
  const Eigen::Matrix3d rotation_ground_base = toEigen(base.getBodyRotation(s));
  const Eigen::Matrix3d rotation_sensor_ground = (rotation_ground_base * mount.rotation).transpose();
  const Eigen::Vector3d acceleration = toEigen(base.findStationAccelerationInGround(s, toSimTK(mount.position)));
  const Eigen::Vector3d g(0.0, 0.0, -gravity_magnitude);
  SensorReading reading;
  reading.specific_force = rotation_sensor_ground * (acceleration - g);
  reading.angular_velocity = rotation_sensor_ground * toEigen(base.getBodyAngularVelocity(s));
  reading.angular_acceleration = rotation_sensor_ground * toEigen(base.getBodyAngularAcceleration(s));
  return reading;
}

BaseState SimbodyModel::baseState(const SimTK::State& s) const {
  BaseState out;
  out.pose = Eigen::Isometry3d::Identity();
  out.pose.linear() = toEigen(base.getBodyRotation(s));
  out.pose.translation() = toEigen(base.getBodyOriginLocation(s));
  out.linear_velocity = toEigen(base.getBodyOriginVelocity(s));
  out.angular_velocity = toEigen(base.getBodyAngularVelocity(s));
  out.linear_acceleration = toEigen(base.getBodyOriginAcceleration(s));
  out.angular_acceleration = toEigen(base.getBodyAngularAcceleration(s));
  return out;
}

}  // namespace gravcomp::sim::detail
