#include "gravcomp/identified_urdf.hpp"

#include <algorithm>
#include <cmath>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification/cross_validation.hpp"
#include "gravcomp/urdf_inertials.hpp"

namespace gravcomp {

WrittenModel writeIdentifiedUrdf(const std::string& nominal_xml, const std::string& source, const UrdfOptions& options,
                                 const ChainSpec& spec, const Eigen::VectorXd& theta, double length_scale,
                                 const std::vector<identification::Hold>& holds, const Eigen::Matrix3d& rotation,
                                 const Eigen::Vector3d& bias) {
  WrittenModel out;
  std::vector<LinkInertial> links;
  for (std::size_t j = 0; j < spec.joints.size(); ++j) {
    const JointSpec& joint = spec.joints[j];
    LinkInertial l;
    l.link = joint.link_name;
    l.mass = theta[static_cast<Eigen::Index>(4 * j)];
    const Eigen::Vector3d moment = theta.segment<3>(static_cast<Eigen::Index>(4 * j + 1));
    if (l.mass > 0.0) {
      l.com = moment / l.mass;
      l.inertia = joint.link.inertia;
      if (l.com.norm() > 2.0 * length_scale)
        out.warnings.push_back("link '" + printable(l.link) + "': the identified centre of mass is " + std::to_string(l.com.norm()) +
                               " m from its frame, beyond the arm's reach; the holds may not excite it");
    }
    links.push_back(l);
    for (const std::string& merged : joint.merged_links)
      if (merged != joint.link_name) out.cleared_links.push_back(merged);
  }
  out.xml = rewriteInertials(nominal_xml, links, out.cleared_links, source);

  // Loaded back, the file must give the identified torques (offsets apart: a URDF has none).
  Chain<double, Dynamic> written(specFromUrdfString(out.xml, options, source + " (identified)"));
  Chain<double, Dynamic> nominal(spec);
  identification::HoldPredictor predicted(nominal, rotation, bias);
  Eigen::VectorXd links_only = theta;
  links_only.tail(nominal.size()).setZero();
  for (const identification::Hold& hold : holds) {
    for (const auto& [index, value] : hold.folded) (void)written.setFoldedJoint(index, value);
    const Eigen::Vector3d g = identification::apparentGravity(rotation, bias, hold.specific_force);
    const Eigen::VectorXd got = compensation(written, hold.q, g);
    const double mismatch = (got - predicted(links_only, hold)).cwiseAbs().maxCoeff();
    out.worst_mismatch = std::isfinite(mismatch) ? std::max(out.worst_mismatch, mismatch) : HUGE_VAL;  // NaN is no match
  }
  return out;
}

}  // namespace gravcomp
