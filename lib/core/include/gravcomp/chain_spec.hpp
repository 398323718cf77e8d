#pragma once
// ChainSpec: the plain, loader-neutral description of a serial chain, in the user's own frames.
// The DH builder and the URDF loader produce one; Chain<Scalar, N> compiles it for computing.

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/types.hpp"

namespace gravcomp {

/// Mass properties of one rigid link, in the link's own frame.
struct MassProperties {
  double mass = 0.0;                                        ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            ///< m, centre of mass in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();        ///< kg m^2, about the COM, link-frame axes
};

/// One movable joint and the link it carries (its child).
///
/// Frames follow URDF: with R, p the joint's fixed placement in the parent link frame,
///   revolute:  X_parent_child(q) = [R, p] * Rot(axis, q)
///   prismatic: X_parent_child(q) = [R, p] * Trans(axis * q)
/// so the child link frame has its origin on the joint axis.
struct JointSpec {
  std::string name;                                          ///< joint name (for messages)
  std::string link_name;                                     ///< child link name
  JointType type = JointType::Revolute;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();    ///< R: child-at-zero axes in the parent frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        ///< p: m, joint origin in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< in the child frame; normalized when compiled
  MassProperties link;                                       ///< the child link's mass properties
  double lower = -std::numeric_limits<double>::infinity();   ///< rad or m
  double upper = std::numeric_limits<double>::infinity();    ///< rad or m
  /// What the actuator can do, from URDF <limit effort velocity>; infinity when not given.
  double effort = std::numeric_limits<double>::infinity();   ///< N m or N
  double velocity = std::numeric_limits<double>::infinity(); ///< rad/s or m/s
  /// Links rigidly merged into this chain link by a loader (fixed joints below it), for reports.
  std::vector<std::string> merged_links;
};

/// A movable joint off the chain (the other arm of a torso, a head, a gripper's fingers): the
/// rigid body below it hangs from a chain link, or from another folded body, through this joint.
/// Its position is a run-time input (Chain::setFoldedJoint), `value` at construction.
struct FoldedJointSpec {
  std::string name;                                          ///< joint name, the key for setFoldedJoint
  std::string link_name;                                     ///< its child link
  JointType type = JointType::Revolute;
  int chain_link = 0;   ///< index of the chain link (= chain joint) whose load this body adds to
  int parent = -1;      ///< index into ChainSpec::folded of the folded body it hangs from; -1: the chain link
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();    ///< joint placement in the parent body's frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        ///< m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< in its child frame; normalized when compiled
  MassProperties link;                                       ///< the rigid body below the joint, child frame
  double lower = -std::numeric_limits<double>::infinity();   ///< rad or m (reported, not enforced)
  double upper = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();   ///< N m or N (reported)
  double velocity = std::numeric_limits<double>::infinity(); ///< rad/s or m/s (reported)
  double value = 0.0;                                        ///< rad or m: the position at construction
  /// A mimic joint follows another folded joint: value = multiplier * value(mimic_of) + offset.
  int mimic_of = -1;                                         ///< index into ChainSpec::folded; -1: none
  double multiplier = 1.0, offset = 0.0;
  std::vector<std::string> merged_links;                     ///< as JointSpec::merged_links
};

struct ChainSpec {
  std::string base_name = "base";                            ///< the base frame B's link name
  std::string tip_name;                                      ///< the link whose origin is the tool point
  std::vector<JointSpec> joints;                             ///< base to tip
  /// Folded joints, parents before children; the body of one hanging from chain link i loads
  /// joints 0..i.
  std::vector<FoldedJointSpec> folded;
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();      ///< m, in the last link's frame
  std::vector<std::string> warnings;                         ///< things a loader did that a user should know
};

/// Throws ModelError naming the joint or link when the spec is not physical: an empty chain,
/// a non-finite number, a non-rotation placement, a zero axis, a negative mass, an inertia that is
/// not symmetric positive semi-definite or breaks the triangle inequality, limits lower > upper,
/// or a folded joint whose parent, chain link or mimic master index is out of order.
/// Loaders repair unphysical inertias first (nearestPhysicalInertia), so this holds for them.
void validate(const ChainSpec& spec);

/// Principal-moment check used by validate(); exposed for loaders and tests.
/// Returns an empty string when `inertia` is physical, else a short reason. Values within
/// rounding noise of physical (1e-9 of the trace) count as physical.
std::string inertiaProblem(const Eigen::Matrix3d& inertia);

/// The physical rotational inertia nearest to a symmetric `inertia`, by this rule: keep the
/// principal axes; clamp negative principal moments to zero; then, if the largest moment exceeds
/// the sum of the other two (the triangle inequality), move all three by the same amount d =
/// (I3 - I1 - I2) / 3 towards the plane I1 + I2 = I3 (I1, I2 up by d, I3 down by d) — the
/// smallest such change in the Frobenius norm. A physical input comes back unchanged.
/// Gravity compensation never uses rotational inertia; exactCompensation() and the Simbody
/// harness do, and get this.
Eigen::Matrix3d nearestPhysicalInertia(const Eigen::Matrix3d& inertia);

}  // namespace gravcomp
