#pragma once
// From identified parameters to a URDF: each chain link's <inertial> gets the identified mass and
// centre of mass (with the nominal rotational inertia of its rigid body); links fixed to it lose
// theirs, since their mass is now in it; folded side branches keep theirs (they were known and
// subtracted). The written file is loaded back and must reproduce the identified torques.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain_spec.hpp"
#include "gravcomp/identification/mounting.hpp"
#include "gravcomp/urdf.hpp"

namespace gravcomp {

struct WrittenModel {
  std::string xml;
  std::vector<std::string> cleared_links;  ///< links whose inertial moved into their chain link
  std::vector<std::string> warnings;       ///< e.g. a centre of mass far outside the arm
  double worst_mismatch = 0.0;             ///< N m or N: reloaded URDF vs identified parameters over the holds
};

/// `nominal_xml` (read from `source`, loaded with `options` into `spec`) with the identified
/// parameters `theta` (per link: mass, then first moment m c in the link's frame; MassIdentifier's
/// order) written into its chain links, loaded back and compared over `holds` with the sensor's
/// mounting `rotation` (R_BS) and `bias`. `length_scale` (m): a centre of mass beyond twice it is
/// warned about. Throws UrdfError when the URDF cannot be rewritten or does not load back.
WrittenModel writeIdentifiedUrdf(const std::string& nominal_xml, const std::string& source, const UrdfOptions& options,
                                 const ChainSpec& spec, const Eigen::VectorXd& theta, double length_scale,
                                 const std::vector<identification::Hold>& holds, const Eigen::Matrix3d& rotation,
                                 const Eigen::Vector3d& bias);

}  // namespace gravcomp
