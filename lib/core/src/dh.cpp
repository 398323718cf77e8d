// Modified (Craig) DH rows to a ChainSpec.

#include "gravcomp/dh.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace gravcomp {

ChainSpec specFromModifiedDH(const std::vector<DHRow>& rows, const Eigen::Vector3d& tool_point,
                             const Eigen::Matrix3d& base_rotation, const std::string& base_name) {
  ChainSpec spec;
  spec.base_name = base_name;
  spec.tool_point = tool_point;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DHRow& row = rows[i];
    // RotX(alpha) TransX(a) RotZ(theta) TransZ(d) at q = 0; the joint then turns or slides along z.
    const Eigen::Matrix3d rot_x = Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d rot_z = Eigen::AngleAxisd(row.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    JointSpec joint;
    joint.name = row.joint_name.empty() ? "joint" + std::to_string(i + 1) : row.joint_name;
    joint.link_name = row.link_name.empty() ? "link" + std::to_string(i + 1) : row.link_name;
    joint.type = row.type;
    joint.rotation = rot_x * rot_z;
    joint.position = Eigen::Vector3d(row.a, 0.0, 0.0) + rot_x * Eigen::Vector3d(0.0, 0.0, row.d);
    joint.axis = Eigen::Vector3d::UnitZ();
    joint.link = row.link;
    joint.lower = row.lower;
    joint.upper = row.upper;
    joint.effort = row.effort;
    joint.velocity = row.velocity;
    if (i == 0) {  // frame 0 sits in the base frame turned by base_rotation
      joint.rotation = base_rotation * joint.rotation;
      joint.position = base_rotation * joint.position;
    }
    spec.joints.push_back(joint);
  }
  return spec;
}

}  // namespace gravcomp
