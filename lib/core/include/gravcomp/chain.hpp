#pragma once
// Chain<Scalar, N>: a validated serial chain compiled for fast computation.
//
// Internally every joint gets a "joint frame" J_i: the user's link frame L_i turned by a constant
// rotation so that z_Ji is the joint axis (a modified-DH-like form: fixed placement, then RotZ(q)
// or TransZ(q)). Link frames in the user's convention are recovered with linkRotation().

#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gravcomp/chain_spec.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp {

namespace detail {
// A folded body, compiled: its joint's placement in the parent body's frame (the chain link's
// own frame L_i, or the parent folded body's child frame), and its pose in J_i (kept current).
template <typename Scalar>
struct FoldedBody {
  using Mat3 = Matrix3<Scalar>;
  using Vec3 = Vector3<Scalar>;
  std::string name;
  JointType type = JointType::Revolute;
  int chain_link = 0, parent = -1, mimic_of = -1;
  Scalar multiplier = Scalar(1), offset = Scalar(0), value = Scalar(0);
  Mat3 placement_rotation = Mat3::Identity();
  Vec3 placement_position = Vec3::Zero(), axis = Vec3::UnitZ();
  Scalar mass = Scalar(0);
  Vec3 com = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
  Mat3 rotation_in_link = Mat3::Identity();  // child frame in J_{chain_link}
  Vec3 position_in_link = Vec3::Zero();
};
}  // namespace detail

template <typename Scalar, int N>
class Chain {
  static_assert(N == Dynamic || N > 0, "N is a positive link count or gravcomp::Dynamic");

 public:
  using JointVec = JointVector<Scalar, N>;
  using Vec3 = Vector3<Scalar>;
  using Mat3 = Matrix3<Scalar>;
  using JointRef = Eigen::Ref<JointVec>;             ///< a writable joint vector of size n
  using ConstJointRef = Eigen::Ref<const JointVec>;  ///< a read-only joint vector of size n
  using Isometry = Eigen::Transform<Scalar, 3, Eigen::Isometry>;
  using Jacobian = Eigen::Matrix<Scalar, 6, N>;      ///< rows: linear (m/unit), then angular

  /// Compiles a spec. Throws ModelError when the spec is not physical (see validate()) or,
  /// for a fixed N, when its joint count differs from N.
  explicit Chain(const ChainSpec& spec);

  /// A fixed-size chain as a Dynamic one: the same model, payloads and folded joints as they are
  /// now, so the same torques. For the layers that take Chain<double, Dynamic> (control, the
  /// envelope, identification). Allocates: build it at start-up, not per tick.
  template <int M, typename = std::enable_if_t<N == Dynamic && M != Dynamic>>
  explicit Chain(const Chain<Scalar, M>& fixed);

  int size() const noexcept { return n_; }
  const std::vector<std::string>& jointNames() const noexcept { return joint_names_; }
  const std::vector<std::string>& linkNames() const noexcept { return link_names_; }
  const std::string& baseName() const noexcept { return base_name_; }
  const JointVec& lowerLimits() const noexcept { return lower_; }
  /// The actuators' effort (N m, N) and speed (rad/s, m/s) limits; infinity where none was given.
  const JointVec& effortLimits() const noexcept { return effort_; }
  const JointVec& velocityLimits() const noexcept { return velocity_; }
  const JointVec& upperLimits() const noexcept { return upper_; }
  JointType jointType(int i) const noexcept { return type_[i]; }

  /// Sets the payload carried by link i (mass in kg, centre of mass in link i's own frame, m).
  /// Replaces any payload already there; mass 0 removes it. Allocation-free, for tool changes at
  /// run time. BadIndex / BadValue (negative or non-finite) leave the chain unchanged.
  Status setPayload(int link, Scalar mass, const Vec3& com_in_link) noexcept;
  Status clearPayload(int link) noexcept { return setPayload(link, Scalar(0), Vec3::Zero()); }
  Scalar payloadMass(int link) const noexcept { return payload_mass_[link]; }
  /// The payload's centre of mass in J_link (m); see linkRotation() for the user's link frame.
  const Vec3& payloadCom(int link) const noexcept { return payload_com_[link]; }

  /// Folded joints: movable joints off the chain (ChainSpec::folded), e.g. the other arm of a
  /// torso. Each carries a rigid body that loads the chain link it hangs from; set the joint's
  /// position (rad or m) to keep that load right. Allocation-free. BadIndex for an unknown
  /// name or index, or a mimic joint (it follows its master, which sets it: value = multiplier *
  /// master + offset); BadValue for a non-finite value. Limits are reported, not enforced.
  Status setFoldedJoint(std::string_view name, Scalar value) noexcept { return setFoldedJoint(foldedIndex(name), value); }
  Status setFoldedJoint(int index, Scalar value) noexcept;
  int foldedCount() const noexcept { return static_cast<int>(folded_.size()); }
  /// Index of a folded joint by name, -1 if there is none (look it up once, set by index per tick).
  int foldedIndex(std::string_view name) const noexcept;
  const std::string& foldedName(int index) const noexcept { return folded_[static_cast<std::size_t>(index)].name; }
  Scalar foldedValue(int index) const noexcept { return folded_[static_cast<std::size_t>(index)].value; }
  /// The chain link (= joint index) whose load a folded joint changes.
  int foldedChainLink(int index) const noexcept { return folded_[static_cast<std::size_t>(index)].chain_link; }
  bool foldedIsMimic(int index) const noexcept { return folded_[static_cast<std::size_t>(index)].mimic_of >= 0; }

  // --- compiled data, in joint frames J_i (z = joint axis); used by the algorithms ---------------
  /// Fixed rotation and origin of J_i in J_{i-1} (J_0 = the base frame) at q_i = 0.
  const Mat3& fixedRotation(int i) const noexcept { return fixed_rotation_[i]; }
  const Vec3& fixedPosition(int i) const noexcept { return fixed_position_[i]; }
  /// Mass of link i including its payload and folded bodies (kg), and its first moment m*c in J_i (kg m).
  Scalar mass(int i) const noexcept { return mass_[i]; }
  const Vec3& firstMoment(int i) const noexcept { return first_moment_[i]; }
  /// Link i with its payload and folded bodies as one rigid body, in J_i: centre of mass (m) and rotational inertia
  /// about that centre (kg m^2; the payload is a point mass).
  const Vec3& centerOfMass(int i) const noexcept { return com_[i]; }
  const Mat3& inertia(int i) const noexcept { return inertia_[i]; }
  /// Link i's own rotational inertia about its own COM (payload and folded bodies excluded), J_i
  /// axes; and its own mass/COM.
  const Mat3& linkInertia(int i) const noexcept { return link_inertia_[i]; }
  Scalar linkMass(int i) const noexcept { return link_mass_[i]; }
  const Vec3& linkCom(int i) const noexcept { return link_com_[i]; }
  /// Rotation from the user's link frame L_i to J_i: v_J = linkRotation(i) * v_L.
  const Mat3& linkRotation(int i) const noexcept { return link_rotation_[i]; }
  /// Tool point in J_{n-1} (m).
  const Vec3& toolPointJoint() const noexcept { return tool_point_; }

 private:
  using FoldedBody = detail::FoldedBody<Scalar>;
  template <typename, int>
  friend class Chain;  // the Dynamic chain copies a fixed one

  void refreshLink(int i) noexcept;
  void placeFolded(FoldedBody& body) noexcept;

  int n_ = 0;
  std::string base_name_;
  std::vector<std::string> joint_names_, link_names_;
  JointVec lower_, upper_, effort_, velocity_;
  detail::PerJoint<JointType, N> type_{};
  detail::PerJoint<Mat3, N> fixed_rotation_{}, link_rotation_{}, link_inertia_{}, inertia_{};
  detail::PerJoint<Vec3, N> fixed_position_{}, first_moment_{}, link_com_{}, payload_com_{}, com_{};
  detail::PerJoint<Scalar, N> mass_{}, link_mass_{}, payload_mass_{};
  Vec3 tool_point_ = Vec3::Zero();
  std::vector<FoldedBody> folded_;
};

/// `axis` scaled to unit length without overflow (1e308 components are fine); zero for a zero or
/// non-finite axis.
Eigen::Vector3d unitAxis(const Eigen::Vector3d& axis);

/// The rotation R with R * axis = z for a unit axis (identity for +z, exact for +-x, +-y, -z).
Eigen::Matrix3d rotationTakingAxisToZ(const Eigen::Vector3d& unit_axis);

/// Throws ModelError "the chain has M movable joints but the model is fixed at N = K" when they differ.
void checkJointCount(int expected, int found);

// ------------------------------------------------------------------------------------------------

template <typename Scalar, int N>
Chain<Scalar, N>::Chain(const ChainSpec& spec) {
  validate(spec);
  n_ = static_cast<int>(spec.joints.size());
  if constexpr (N != Dynamic) checkJointCount(N, n_);
  detail::sizePerJoint<JointType, N>(type_, n_);
  detail::sizePerJoint<Mat3, N>(fixed_rotation_, n_);
  detail::sizePerJoint<Mat3, N>(link_rotation_, n_);
  detail::sizePerJoint<Mat3, N>(link_inertia_, n_);
  detail::sizePerJoint<Mat3, N>(inertia_, n_);
  detail::sizePerJoint<Vec3, N>(com_, n_);
  detail::sizePerJoint<Vec3, N>(fixed_position_, n_);
  detail::sizePerJoint<Vec3, N>(first_moment_, n_);
  detail::sizePerJoint<Vec3, N>(link_com_, n_);
  detail::sizePerJoint<Vec3, N>(payload_com_, n_);
  detail::sizePerJoint<Scalar, N>(mass_, n_);
  detail::sizePerJoint<Scalar, N>(link_mass_, n_);
  detail::sizePerJoint<Scalar, N>(payload_mass_, n_);
  lower_.resize(n_);
  effort_.resize(n_);
  velocity_.resize(n_);
  upper_.resize(n_);
  base_name_ = spec.base_name;

  Eigen::Matrix3d parent_link_rotation = Eigen::Matrix3d::Identity();  // L_{i-1} -> J_{i-1}
  for (int i = 0; i < n_; ++i) {
    const JointSpec& js = spec.joints[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d to_joint = rotationTakingAxisToZ(unitAxis(js.axis));  // L_i -> J_i
    type_[i] = js.type;
    fixed_rotation_[i] = (parent_link_rotation * js.rotation * to_joint.transpose()).cast<Scalar>();
    fixed_position_[i] = (parent_link_rotation * js.position).cast<Scalar>();
    link_rotation_[i] = to_joint.cast<Scalar>();
    link_mass_[i] = static_cast<Scalar>(js.link.mass);
    link_com_[i] = (to_joint * js.link.com).cast<Scalar>();
    link_inertia_[i] = (to_joint * js.link.inertia * to_joint.transpose()).cast<Scalar>();
    payload_mass_[i] = Scalar(0);
    payload_com_[i] = Vec3::Zero();
    lower_[i] = static_cast<Scalar>(js.lower);
    upper_[i] = static_cast<Scalar>(js.upper);
    effort_[i] = static_cast<Scalar>(js.effort);
    velocity_[i] = static_cast<Scalar>(js.velocity);
    joint_names_.push_back(js.name);
    link_names_.push_back(js.link_name);
    parent_link_rotation = to_joint;
  }
  tool_point_ = (parent_link_rotation * spec.tool_point).cast<Scalar>();
  folded_.reserve(spec.folded.size());
  for (const FoldedJointSpec& fs : spec.folded) {
    FoldedBody body;
    body.name = fs.name;
    body.type = fs.type;
    body.chain_link = fs.chain_link;
    body.parent = fs.parent;
    body.mimic_of = fs.mimic_of;
    body.multiplier = static_cast<Scalar>(fs.multiplier);
    body.offset = static_cast<Scalar>(fs.offset);
    body.value = static_cast<Scalar>(fs.value);
    body.placement_rotation = fs.rotation.cast<Scalar>();
    body.placement_position = fs.position.cast<Scalar>();
    body.axis = unitAxis(fs.axis).cast<Scalar>();
    body.mass = static_cast<Scalar>(fs.link.mass);
    body.com = fs.link.com.cast<Scalar>();
    body.inertia = fs.link.inertia.cast<Scalar>();
    folded_.push_back(body);
  }
  for (FoldedBody& body : folded_)
    if (body.mimic_of >= 0) body.value = body.multiplier * folded_[static_cast<std::size_t>(body.mimic_of)].value + body.offset;
  for (int i = 0; i < n_; ++i) refreshLink(i);
}

template <typename Scalar, int N>
template <int M, typename>
Chain<Scalar, N>::Chain(const Chain<Scalar, M>& fixed)
    : n_(fixed.n_), base_name_(fixed.base_name_), joint_names_(fixed.joint_names_), link_names_(fixed.link_names_),
      lower_(fixed.lower_), upper_(fixed.upper_), effort_(fixed.effort_), velocity_(fixed.velocity_),
      tool_point_(fixed.tool_point_), folded_(fixed.folded_) {
  // The per-joint storage: std::array there, std::vector here. Grouped by kind.
  const auto copy = [](auto& to, const auto& from) { to.assign(from.begin(), from.end()); };
  copy(type_, fixed.type_);
  copy(fixed_rotation_, fixed.fixed_rotation_), copy(link_rotation_, fixed.link_rotation_);
  copy(link_inertia_, fixed.link_inertia_), copy(inertia_, fixed.inertia_);
  copy(fixed_position_, fixed.fixed_position_), copy(first_moment_, fixed.first_moment_);
  copy(link_com_, fixed.link_com_), copy(payload_com_, fixed.payload_com_), copy(com_, fixed.com_);
  copy(mass_, fixed.mass_), copy(link_mass_, fixed.link_mass_), copy(payload_mass_, fixed.payload_mass_);
}

template <typename Scalar, int N>
int Chain<Scalar, N>::foldedIndex(std::string_view name) const noexcept {
  for (std::size_t k = 0; k < folded_.size(); ++k)
    if (std::string_view(folded_[k].name) == name) return static_cast<int>(k);
  return -1;
}

template <typename Scalar, int N>
Status Chain<Scalar, N>::setFoldedJoint(int index, Scalar value) noexcept {
  if (index < 0 || index >= foldedCount() || folded_[static_cast<std::size_t>(index)].mimic_of >= 0) return Status::BadIndex;
  if (!std::isfinite(value)) return Status::BadValue;
  FoldedBody& master = folded_[static_cast<std::size_t>(index)];
  master.value = value;
  for (FoldedBody& follower : folded_)
    if (follower.mimic_of == index) follower.value = follower.multiplier * value + follower.offset;
  refreshLink(master.chain_link);  // after the followers moved: they may hang from the same link
  for (const FoldedBody& follower : folded_)
    if (follower.mimic_of == index && follower.chain_link != master.chain_link) refreshLink(follower.chain_link);
  return Status::Ok;
}

// The pose of a folded body's child frame in J_{chain_link}; its parent's pose must be current.
template <typename Scalar, int N>
void Chain<Scalar, N>::placeFolded(FoldedBody& body) noexcept {
  Mat3 parent_rotation = link_rotation_[body.chain_link];  // L_i -> J_i
  Vec3 parent_position = Vec3::Zero();
  if (body.parent >= 0) {
    const FoldedBody& parent = folded_[static_cast<std::size_t>(body.parent)];
    parent_rotation = parent.rotation_in_link;
    parent_position = parent.position_in_link;
  }
  Mat3 motion = Mat3::Identity();
  Vec3 shift = Vec3::Zero();
  if (body.type == JointType::Revolute) {  // Rodrigues about the unit axis
    Mat3 k;
    k << Scalar(0), -body.axis.z(), body.axis.y(), body.axis.z(), Scalar(0), -body.axis.x(), -body.axis.y(),
        body.axis.x(), Scalar(0);
    motion += std::sin(body.value) * k + (Scalar(1) - std::cos(body.value)) * k * k;
  } else {
    shift = body.axis * body.value;
  }
  body.rotation_in_link = parent_rotation * body.placement_rotation * motion;
  body.position_in_link = parent_position + parent_rotation * (body.placement_position + body.placement_rotation * shift);
}

template <typename Scalar, int N>
Status Chain<Scalar, N>::setPayload(int link, Scalar mass, const Vec3& com_in_link) noexcept {
  if (link < 0 || link >= n_) return Status::BadIndex;
  if (!std::isfinite(mass) || mass < Scalar(0) || !com_in_link.allFinite()) return Status::BadValue;
  payload_mass_[link] = mass;
  payload_com_[link] = link_rotation_[link] * com_in_link;
  refreshLink(link);
  return Status::Ok;
}

template <typename Scalar, int N>
void Chain<Scalar, N>::refreshLink(int i) noexcept {
  mass_[i] = link_mass_[i] + payload_mass_[i];
  first_moment_[i] = link_mass_[i] * link_com_[i] + payload_mass_[i] * payload_com_[i];
  for (FoldedBody& body : folded_) {  // parents come before children
    if (body.chain_link != i) continue;
    placeFolded(body);
    mass_[i] += body.mass;
    first_moment_[i] += body.mass * (body.rotation_in_link * body.com + body.position_in_link);
  }
  com_[i] = mass_[i] > Scalar(0) ? Vec3(first_moment_[i] / mass_[i]) : link_com_[i];
  // Parallel-axis theorem: every part's inertia about the combined centre of mass.
  const auto shifted = [](Scalar m, const Vec3& d) -> Mat3 {
    return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  };
  inertia_[i] = link_inertia_[i] + shifted(link_mass_[i], link_com_[i] - com_[i]) +
                shifted(payload_mass_[i], payload_com_[i] - com_[i]);
  for (const FoldedBody& body : folded_) {
    if (body.chain_link != i) continue;
    const Vec3 com = body.rotation_in_link * body.com + body.position_in_link;
    inertia_[i] += body.rotation_in_link * body.inertia * body.rotation_in_link.transpose() + shifted(body.mass, com - com_[i]);
  }
}

// The common link counts are compiled into libgravcomp; other N build from this header.
extern template class Chain<double, 3>;
extern template class Chain<double, 6>;
extern template class Chain<double, 7>;
extern template class Chain<double, Dynamic>;

}  // namespace gravcomp
