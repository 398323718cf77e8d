// A URDF tree as a Simbody multibody on a prescribed moving base.
// Compiled without NDEBUG (see lib/CMakeLists.txt): Debian's Simbody is built that way.

#include "simbody_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gravcomp/urdf.hpp"
#include "gravcomp/urdf_model.hpp"
#include "urdf_reading.hpp"

namespace gravcomp::simbody::detail {

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Matrix3d toEigen(const SimTK::Rotation& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

std::string firstWords(const std::exception& e) { return printable(oneLine(e.what()), 300); }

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

SimTK::Transform jointMotion(const urdf::Joint& joint, double position, const std::string& source) {
  const SimTK::UnitVec3 axis = jointAxis(joint, source);
  if (joint.type == urdf::Joint::PRISMATIC) return SimTK::Transform(position * SimTK::Vec3(axis));
  return SimTK::Transform(SimTK::Rotation(position, axis), SimTK::Vec3(0));
}

}  // namespace

void SimbodyModel::fail(const std::string& what) const { failOnUrdf(source, what); }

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
  // A massless body has nothing to turn: its inertia is zero, as the loader combines it.
  if (in.mass == 0) return SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0));
  const SimTK::Transform frame = toSimTK(in.origin);
  const SimTK::Mat33 about_com_inertial(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
  if (!about_com_inertial.isFinite()) fail("link '" + link.name + "' has a non-finite inertia");
  // The loader's rule, by this code's own means: Simbody refuses unphysical inertias outright.
  const SimTK::Mat33 about_com = frame.R() * physicalInertia(about_com_inertial) * ~frame.R();
  try {
    const SimTK::Inertia about_origin = SimTK::Inertia(about_com).shiftFromMassCenter(frame.p(), in.mass);
    return SimTK::MassProperties(in.mass, frame.p(), about_origin);
  } catch (const std::exception& e) {
    fail("Simbody rejects the inertia of link '" + link.name + "' (" + firstWords(e) + ")");
  }
}

// Below the base: the path links and everything hanging from those past the first movable
// joint. Chain joints become Pin or Slider; fixed joints and the rest, Welds (movable joints at
// their folded positions). The base's own links and side branches are the base: not added.
void SimbodyModel::addBodies(const urdf::ModelInterface& model, const std::string& base_link,
                             const std::vector<std::string>& path_links, const std::map<std::string, double>& folded) {
  const std::set<std::string> on_path(path_links.begin(), path_links.end());
  struct Pending {
    urdf::LinkConstSharedPtr link;
    SimTK::MobilizedBody parent;
    bool in_base;  // still in the base's body: only the path continues
  };
  std::vector<Pending> stack{{model.getLink(base_link), base, true}};
  while (!stack.empty()) {
    Pending pending = stack.back();
    stack.pop_back();
    const urdf::Link& link = *pending.link;
    for (std::size_t c = 0; c < link.child_links.size(); ++c) {
      const urdf::LinkConstSharedPtr& child = link.child_links[c];
      const urdf::Joint& joint = *link.child_joints[c];
      if (pending.in_base && !on_path.count(child->name)) continue;
      // Links of the base's own body are the base: their masses are not read (nor by the loader).
      const bool base_body = pending.in_base && !turnsOrSlides(joint);
      const SimTK::Body::Rigid body(base_body ? SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0))
                                              : massProperties(*child));
      const SimTK::Transform origin = toSimTK(joint.parent_to_joint_origin_transform);
      SimTK::MobilizedBody mobod;
      const auto position = std::find(names.begin(), names.end(), joint.name);
      if (position != names.end() && on_path.count(child->name)) {
        const bool prismatic = joint.type == urdf::Joint::PRISMATIC;
        // A Pin turns about z of its frames, a Slider moves along x: point that axis along the joint's.
        const SimTK::UnitVec3 axis = jointAxis(joint, source);
        const SimTK::Rotation align = prismatic ? SimTK::Rotation(axis, SimTK::XAxis) : SimTK::Rotation(axis, SimTK::ZAxis);
        const SimTK::Transform inboard = origin * SimTK::Transform(align), outboard(align);
        if (prismatic)
          mobod = SimTK::MobilizedBody::Slider(pending.parent, inboard, body, outboard);
        else
          mobod = SimTK::MobilizedBody::Pin(pending.parent, inboard, body, outboard);
        const auto index = static_cast<std::size_t>(position - names.begin());
        chain[index] = mobod;
        slides[index] = prismatic;
      } else {  // fixed (floating and planar too, at their origin), or movable off the chain
        const auto position = folded.find(joint.name);
        const SimTK::Transform placed =
            turnsOrSlides(joint) && position != folded.end() ? origin * jointMotion(joint, position->second, source) : origin;
        mobod = SimTK::MobilizedBody::Weld(pending.parent, placed, body, SimTK::Transform());
      }
      links[child->name] = mobod;
      stack.push_back({child, mobod, base_body});
    }
  }
}

UrdfDocument SimbodyModel::read(const std::string& urdf_path) {
  try {
    return UrdfDocument{readUrdfText(urdf_path), "'" + urdf_path + "'"};
  } catch (const UrdfError& e) {
    throw HarnessError(std::string("harness: ") + e.what());
  }
}

namespace {

std::string joinedNames(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return "(" + list + ")";
}

}  // namespace

// The loader and the harness read the same document each their own way; a chain or a set of
// folded joints they disagree on is an error, not a silent difference.
void SimbodyModel::checkSameChain(const ChainSpec& spec, const HarnessChain& own) const {
  std::vector<std::string> loader_joints, loader_folded, own_folded;
  for (const JointSpec& joint : spec.joints) loader_joints.push_back(joint.name);
  for (const FoldedJointSpec& joint : spec.folded) loader_folded.push_back(joint.name);
  for (const auto& [name, position] : own.folded) own_folded.push_back(name);
  std::sort(loader_folded.begin(), loader_folded.end());
  if (loader_joints != own.joints)
    fail("the harness reads the chain joints " + joinedNames(own.joints) + " where the loader reads " + joinedNames(loader_joints));
  if (loader_folded != own_folded)
    fail("the harness reads the folded joints " + joinedNames(own_folded) + " where the loader reads " + joinedNames(loader_folded));
}

void SimbodyModel::build(const UrdfDocument& document, const BaseTrajectory& base_motion, const ChainChoice& choice, double g) {
  if (!std::isfinite(g) || g < 0) throw HarnessError("harness: gravity must be a finite, non-negative magnitude in m/s^2");
  gravity_magnitude = g;
  motion = base_motion;
  source = document.source;
  // The loader reads the document first, so that the harness refuses what the loader refuses,
  // with its messages; its joint limits are the plant's. Everything else is read from urdfdom's
  // model by this harness's own code.
  std::shared_ptr<const urdf::ModelInterface> model;
  ChainSpec spec;
  try {
    UrdfOptions options;
    options.base = choice.base;
    options.tip = choice.tip;
    options.strict = choice.strict;
    spec = specFromUrdfString(document.xml, options, source);
    model = parseUrdfModel(document.xml, source);
  } catch (const UrdfError& e) {
    throw HarnessError(std::string("harness: ") + e.what());
  }
  const HarnessChain own = chooseChain(*model, choice, source);
  checkSameChain(spec, own);
  names = own.joints;
  effort.clear();
  lower.clear();
  upper.clear();
  for (const JointSpec& joint : spec.joints) {
    effort.push_back(joint.effort);
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
  }
  buildBase();
  chain.assign(names.size(), SimTK::MobilizedBody());
  slides.assign(names.size(), false);
  links.clear();
  links[own.base] = base;
  tip = spec.tip_name;  // the tool point is its origin
  addBodies(*model, own.base, own.path, own.folded);
  for (std::size_t i = 0; i < chain.size(); ++i)
    if (chain[i].isEmptyHandle()) fail("joint '" + names[i] + "' of the chain was not found below the base");
  gravity = SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(0, 0, -1), gravity_magnitude);
}

SensorReading SimbodyModel::sensor(const SimTK::State& s, const SensorMount& mount) const {
  if (mount.link >= static_cast<int>(chain.size()))
    throw HarnessError("sensor: on link " + std::to_string(mount.link) + " of a chain of " + std::to_string(chain.size()) + " links");
  const SimTK::MobilizedBody& body = mount.link < 0 ? base : chain[static_cast<std::size_t>(mount.link)];
  const Eigen::Matrix3d rotation_ground_body = toEigen(body.getBodyRotation(s));
  const Eigen::Matrix3d rotation_sensor_ground = (rotation_ground_body * mount.rotation).transpose();
  const Eigen::Vector3d acceleration = toEigen(body.findStationAccelerationInGround(s, toSimTK(mount.position)));
  const Eigen::Vector3d g(0.0, 0.0, -gravity_magnitude);
  SensorReading reading;
  reading.specific_force = rotation_sensor_ground * (acceleration - g);
  reading.angular_velocity = rotation_sensor_ground * toEigen(body.getBodyAngularVelocity(s));
  reading.angular_acceleration = rotation_sensor_ground * toEigen(body.getBodyAngularAcceleration(s));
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

}  // namespace gravcomp::simbody::detail
