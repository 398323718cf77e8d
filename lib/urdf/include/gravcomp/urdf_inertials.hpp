#pragma once
// Rewrites the <inertial> elements of named links in a URDF document, leaving every other byte as
// it was (comments, <gazebo>, <transmission>, formatting), so that an identified model is the
// user's own file with new masses.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace gravcomp {

struct LinkInertial {
  std::string link;
  double mass = 0.0;                                   ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       ///< m, link frame (written as origin xyz, rpy 0)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   ///< kg m^2, about the COM, link axes
};

/// `xml` with each listed link's <inertial> replaced (or added), and the <inertial> of each link in
/// `cleared` removed (a link without one has no mass). Throws UrdfError, naming `source`, when a
/// link is not found exactly once or the document is not well-formed where it is edited.
std::string rewriteInertials(const std::string& xml, const std::vector<LinkInertial>& links,
                             const std::vector<std::string>& cleared, const std::string& source);

}  // namespace gravcomp
