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
};

struct ChainSpec {
  std::string base_name = "base";                            ///< the base (root) frame's name
  std::vector<JointSpec> joints;                             ///< root to tip
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();      ///< m, in the last link's frame
  std::vector<std::string> warnings;                         ///< things a loader did that a user should know
};

/// Throws ModelError naming the joint or link when the spec is not physical: an empty chain,
/// a non-finite number, a non-rotation placement, a zero axis, a negative mass, an inertia that is
/// not symmetric positive semi-definite or breaks the triangle inequality, or limits lower > upper.
void validate(const ChainSpec& spec);

/// Principal-moment check used by validate(); exposed for loaders and tests.
/// Returns an empty string when `inertia` is physical, else a short reason.
std::string inertiaProblem(const Eigen::Matrix3d& inertia);

}  // namespace gravcomp
