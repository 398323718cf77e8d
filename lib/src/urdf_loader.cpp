// URDF (urdfdom) to ChainSpec: pick the root-to-tip path, fold everything rigid into chain links.

#include "gravcomp/urdf.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

#include "urdf_parse.hpp"

namespace gravcomp {
namespace {

using Pose = Eigen::Isometry3d;

Pose toPose(const urdf::Pose& pose) {
  Pose out = Pose::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  out.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

bool isMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

const char* typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// A point mass with inertia, in some body frame; summed into one rigid body.
struct MassPart {
  double mass;
  Eigen::Vector3d com;
  Eigen::Matrix3d inertia;  // about com, body axes
};

MassProperties combine(const std::vector<MassPart>& parts) {
  MassProperties total;
  for (const MassPart& part : parts) total.mass += part.mass;
  if (total.mass <= 0.0) return total;
  for (const MassPart& part : parts) total.com += part.mass * part.com;
  total.com /= total.mass;
  for (const MassPart& part : parts) {  // parallel-axis theorem onto the combined COM
    const Eigen::Vector3d d = part.com - total.com;
    total.inertia += part.inertia + part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  total.inertia = 0.5 * (total.inertia + total.inertia.transpose());
  return total;
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& model, std::string source) : model_(model), source_(std::move(source)) {}

  ChainSpec build(const UrdfOptions& options) {
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    if (!root) fail("it has no root link");
    checkSupportedJoints();
    const urdf::LinkConstSharedPtr tip = options.tip.empty() ? defaultTip(root) : namedTip(options.tip);
    const std::vector<urdf::LinkConstSharedPtr> path = pathFromRoot(tip);

    ChainSpec spec;
    spec.base_name = root->name;
    // Walk the path; a body starts at the root or at the child of a movable joint.
    Pose body_from_link = Pose::Identity();  // pose of the current path link in the current body frame
    std::set<std::string> on_path;
    for (const auto& link : path) on_path.insert(link->name);
    std::vector<std::vector<urdf::LinkConstSharedPtr>> body_links(1);
    std::vector<std::vector<Pose>> body_poses(1);
    body_links[0].push_back(path[0]);
    body_poses[0].push_back(Pose::Identity());
    for (std::size_t k = 1; k < path.size(); ++k) {
      const urdf::Joint& joint = *path[k]->parent_joint;
      const Pose origin = toPose(joint.parent_to_joint_origin_transform);
      if (isMovable(joint)) {
        spec.joints.push_back(jointSpec(joint, body_from_link * origin));
        body_from_link = Pose::Identity();
        body_links.emplace_back();
        body_poses.emplace_back();
      } else {
        body_from_link = body_from_link * origin;
      }
      body_links.back().push_back(path[k]);
      body_poses.back().push_back(body_from_link);
    }
    if (spec.joints.empty()) fail("there is no movable joint between the root '" + root->name + "' and the tip '" + tip->name + "'");
    spec.tool_point = body_from_link.translation();

    // Mass of each chain body: its path links and whatever hangs off them outside the path.
    for (std::size_t b = 1; b < body_links.size(); ++b) {
      std::vector<MassPart> parts;
      for (std::size_t l = 0; l < body_links[b].size(); ++l) collect(body_links[b][l], body_poses[b][l], on_path, parts);
      spec.joints[b - 1].link = combine(parts);
    }
    for (std::size_t l = 0; l < body_links[0].size(); ++l) {  // the root body: only to warn about joints
      std::vector<MassPart> ignored;
      collect(body_links[0][l], body_poses[0][l], on_path, ignored);
    }
    spec.warnings = warnings_;
    try {
      validate(spec);
    } catch (const ModelError& e) {
      fail(e.what());
    }
    return spec;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw UrdfError("URDF " + source_ + ": " + what); }

  void checkSupportedJoints() const {
    for (const auto& [name, joint] : model_.joints_) {
      if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR || joint->type == urdf::Joint::UNKNOWN)
        fail("joint '" + name + "' has unsupported type " + typeName(joint->type) +
             " (gravcomp handles revolute, continuous, prismatic and fixed joints on a fixed base)");
    }
  }

  urdf::LinkConstSharedPtr namedTip(const std::string& name) const {
    const urdf::LinkConstSharedPtr link = model_.getLink(name);
    if (!link) fail("it has no link named '" + name + "' (asked for as the tip); candidates: " + candidateTips());
    return link;
  }

  std::vector<urdf::LinkConstSharedPtr> pathFromRoot(urdf::LinkConstSharedPtr link) const {
    std::vector<urdf::LinkConstSharedPtr> path;
    for (; link; link = link->getParent()) path.push_back(link);
    std::reverse(path.begin(), path.end());
    return path;
  }

  static int movableJointsAbove(urdf::LinkConstSharedPtr link) {
    int count = 0;
    for (; link && link->parent_joint; link = link->getParent()) count += isMovable(*link->parent_joint) ? 1 : 0;
    return count;
  }

  std::vector<urdf::LinkConstSharedPtr> leaves() const {
    std::vector<urdf::LinkConstSharedPtr> out;
    for (const auto& [name, link] : model_.links_)
      if (link->child_links.empty()) out.push_back(link);
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    return out;
  }

  std::string candidateTips() const {
    std::string list;
    for (const auto& leaf : leaves())
      if (movableJointsAbove(leaf) > 0) list += (list.empty() ? "" : ", ") + leaf->name;
    return list.empty() ? "none (no link has a movable joint above it)" : list;
  }

  // The only movable branch, continued down a single line of fixed joints.
  urdf::LinkConstSharedPtr defaultTip(const urdf::LinkConstSharedPtr& root) const {
    urdf::LinkConstSharedPtr deepest;
    int most = 0;
    for (const auto& [name, joint] : model_.joints_) {
      if (!isMovable(*joint)) continue;
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      const int count = movableJointsAbove(child);
      if (count > most) most = count, deepest = child;
    }
    if (!deepest) fail("it has no movable joint below the root '" + root->name + "'");
    // Every movable joint must lie on the path to the deepest one, else the tree has branches.
    std::set<std::string> path_joints;
    for (auto link = deepest; link && link->parent_joint; link = link->getParent()) path_joints.insert(link->parent_joint->name);
    for (const auto& [name, joint] : model_.joints_)
      if (isMovable(*joint) && !path_joints.count(name))
        fail("it has more than one movable branch; name the tip link, one of: " + candidateTips());
    urdf::LinkConstSharedPtr tip = deepest;
    while (tip->child_links.size() == 1 && !isMovable(*tip->child_joints[0])) tip = tip->child_links[0];
    return tip;
  }

  JointSpec jointSpec(const urdf::Joint& joint, const Pose& placement) const {
    if (joint.mimic) fail("joint '" + joint.name + "' mimics '" + joint.mimic->joint_name + "': mimic joints on the chain are not supported");
    JointSpec spec;
    spec.name = joint.name;
    spec.link_name = joint.child_link_name;
    spec.type = joint.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    spec.rotation = placement.linear();
    spec.position = placement.translation();
    spec.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!spec.axis.allFinite() || spec.axis.norm() < 1e-12) fail("joint '" + joint.name + "' has a zero or non-finite axis");
    spec.axis.normalize();
    if (joint.type != urdf::Joint::CONTINUOUS && joint.limits) {
      spec.lower = joint.limits->lower;
      spec.upper = joint.limits->upper;
      if (spec.lower == 0.0 && spec.upper == 0.0) {  // URDF's way of writing "no limits given"
        spec.lower = -std::numeric_limits<double>::infinity();
        spec.upper = std::numeric_limits<double>::infinity();
      }
    }
    return spec;
  }

  // Adds `link` (at `pose` in the body frame) and, recursively, every child not on the path.
  void collect(const urdf::LinkConstSharedPtr& link, const Pose& pose, const std::set<std::string>& on_path,
               std::vector<MassPart>& parts) {
    if (link->inertial) parts.push_back(massPart(*link, pose));
    for (std::size_t c = 0; c < link->child_links.size(); ++c) {
      const urdf::LinkConstSharedPtr& child = link->child_links[c];
      if (on_path.count(child->name)) continue;
      const urdf::Joint& joint = *link->child_joints[c];
      if (isMovable(joint))
        warnings_.push_back("joint '" + joint.name + "' is off the chain to the tip; its subtree is folded at position 0");
      collect(child, pose * toPose(joint.parent_to_joint_origin_transform), on_path, parts);
    }
  }

  MassPart massPart(const urdf::Link& link, const Pose& pose) const {
    const urdf::Inertial& inertial = *link.inertial;
    if (!std::isfinite(inertial.mass)) fail("link '" + link.name + "': mass is not finite");
    if (inertial.mass < 0) fail("link '" + link.name + "': mass " + std::to_string(inertial.mass) + " kg is negative");
    Eigen::Matrix3d inertia;
    inertia << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
        inertial.iyz, inertial.izz;
    const std::string problem = inertiaProblem(inertia);
    if (!problem.empty()) fail("link '" + link.name + "': inertia " + problem);
    const Pose frame = pose * toPose(inertial.origin);  // inertial frame in the body frame
    if (!frame.matrix().allFinite()) fail("link '" + link.name + "': inertial origin is not finite");
    return MassPart{inertial.mass, frame.translation(), frame.linear() * inertia * frame.linear().transpose()};
  }

  const urdf::ModelInterface& model_;
  std::string source_;
  std::vector<std::string> warnings_;
};

}  // namespace

ChainSpec specFromUrdfString(const std::string& xml, const UrdfOptions& options, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = detail::parseUrdfQuietly(xml, source);
  return ChainBuilder(*model, source).build(options);
}

ChainSpec specFromUrdfFile(const std::string& path, const UrdfOptions& options) {
  return specFromUrdfString(detail::readUrdfFile(path), options, "'" + path + "'");
}

}  // namespace gravcomp
