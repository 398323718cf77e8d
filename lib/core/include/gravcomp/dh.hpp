#pragma once
// Chains from a modified (Craig) Denavit-Hartenberg table (thesis §2.2, docs/design.md §2):
//   T(i-1, i) = RotX(alpha_{i-1}) * TransX(a_{i-1}) * RotZ(theta_i) * TransZ(d_i)
// Joint i moves about / along z_i. Its variable q_i adds to theta_i (revolute) or d_i (prismatic),
// so theta / d in the row are the offsets at q_i = 0.

#include <string>
#include <vector>

#include "gravcomp/chain_spec.hpp"

namespace gravcomp {

struct DHRow {
  std::string joint_name;
  std::string link_name;
  JointType type = JointType::Revolute;
  double alpha = 0.0;   ///< alpha_{i-1}, rad
  double a = 0.0;       ///< a_{i-1}, m
  double theta = 0.0;   ///< rad: offset (revolute) or constant (prismatic)
  double d = 0.0;       ///< m: constant (revolute) or offset (prismatic)
  MassProperties link;  ///< in DH frame i
  double lower = -std::numeric_limits<double>::infinity();  ///< limits on q_i, rad or m
  double upper = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();    ///< N m or N the actuator can apply
  double velocity = std::numeric_limits<double>::infinity();  ///< rad/s or m/s
};

/// A spec whose link frames are the DH frames; the base frame is frame 0 turned by
/// base_rotation (v_base = base_rotation * v_0). tool_point is in the last DH frame (m).
ChainSpec specFromModifiedDH(const std::vector<DHRow>& rows,
                             const Eigen::Vector3d& tool_point = Eigen::Vector3d::Zero(),
                             const Eigen::Matrix3d& base_rotation = Eigen::Matrix3d::Identity(),
                             const std::string& base_name = "base");

}  // namespace gravcomp
