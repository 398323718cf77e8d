// URDF (urdfdom) to ChainSpec: choose the base-to-tip path, fold everything rigid into chain
// links, keep movable joints off the path as folded bodies.

#include "gravcomp/urdf.hpp"
#include "gravcomp/urdf_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

#include "urdf_parse.hpp"
#include "urdf_tree.hpp"

namespace gravcomp {
namespace {

using detail::isMovable;
using detail::UrdfTree;
using Pose = Eigen::Isometry3d;

Pose toPose(const urdf::Pose& pose) {
  Pose out = Pose::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  out.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

bool isFreeJoint(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::FLOATING || joint.type == urdf::Joint::PLANAR || joint.type == urdf::Joint::UNKNOWN;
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

std::string nameList(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  std::string list;
  const std::size_t shown = std::min<std::size_t>(names.size(), 20);
  for (std::size_t k = 0; k < shown; ++k) list += (k ? ", " : "") + names[k];
  if (names.size() > shown) list += ", ... (" + std::to_string(names.size()) + " in all)";
  return list;
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& model, std::string source, const UrdfOptions& options)
      : model_(model), source_(std::move(source)), options_(options), tree_(model, source_) {}

  ChainSpec build() {
    if (options_.strict) checkEveryLink();
    const int base = options_.base.empty() ? tree_.root() : namedLink(options_.base, "base");
    const int tip = options_.tip.empty() ? defaultTip(base) : namedLink(options_.tip, "tip");
    if (!tree_.isAtOrBelow(tip, base))
      fail("the tip '" + tree_.name(tip) + "' is not below the base '" + tree_.name(base) + "'; links below the base that end a movable branch: " + candidateTips(base));
    const std::vector<int> path = tree_.path(base, tip);
    on_path_.assign(static_cast<std::size_t>(tree_.size()), false);
    for (int link : path) on_path_[static_cast<std::size_t>(link)] = true;

    ChainSpec spec;
    spec.base_name = tree_.name(base);
    spec.tip_name = tree_.name(tip);
    // Walk the path; a chain body starts at the child of each movable joint. The base's own body
    // (the links before the first movable joint) is the base: not read.
    Pose body_from_link = Pose::Identity();  // pose of the current path link in the current body frame
    std::vector<std::vector<std::pair<int, Pose>>> body_links;
    for (std::size_t k = 1; k < path.size(); ++k) {
      const urdf::Joint& joint = *tree_.node(path[k]).joint;
      const Pose origin = toPose(joint.parent_to_joint_origin_transform);
      if (isFreeJoint(joint))
        fail("joint '" + joint.name + "' on the chain from '" + spec.base_name + "' to '" + spec.tip_name + "' is " +
             detail::jointTypeName(joint.type) + "; a chain has revolute, continuous, prismatic and fixed joints " +
             "(choose a base below it: --base / UrdfOptions::base, e.g. '" + joint.child_link_name + "')");
      if (isMovable(joint)) {
        spec.joints.push_back(jointSpec(joint, body_from_link * origin));
        body_from_link = Pose::Identity();
        body_links.emplace_back();
      } else {
        body_from_link = body_from_link * origin;
      }
      if (!body_links.empty()) body_links.back().emplace_back(path[k], body_from_link);
    }
    if (spec.joints.empty())
      fail("there is no movable joint between the base '" + spec.base_name + "' and the tip '" + spec.tip_name + "'");
    spec.tool_point = body_from_link.translation();

    for (std::size_t b = 0; b < body_links.size(); ++b) {
      std::vector<MassPart> parts;
      collect(body_links[b], static_cast<int>(b), -1, parts, spec.joints[b].merged_links);
      spec.joints[b].link = combine(parts);
    }
    foldPending(spec);
    resolveMimics(spec);
    warnAboutFolds(spec);
    for (const std::string& warning : warnings_) spec.warnings.push_back(printable(warning));
    try {
      validate(spec);
    } catch (const ModelError& e) {
      fail(e.what());
    }
    return spec;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw UrdfError(printable("URDF " + source_ + ": " + what));
  }

  // Strict mode: what the loader refused before it learnt to repair: every link's mass and
  // inertia, and floating or planar joints anywhere.
  void checkEveryLink() const {
    for (const auto& [name, joint] : model_.joints_)
      if (isFreeJoint(*joint))
        fail("joint '" + name + "' has unsupported type " + detail::jointTypeName(joint->type) +
             " (strict: revolute, continuous, prismatic and fixed joints only)");
    for (int i = 0; i < tree_.size(); ++i) {
      const urdf::Link& link = *tree_.node(i).link;
      if (!link.inertial) continue;
      checkMass(link);
      const std::string problem = inertiaProblem(urdfInertia(*link.inertial));
      if (!problem.empty()) fail("link '" + link.name + "': inertia " + problem);
    }
  }

  int namedLink(const std::string& name, const std::string& role) const {
    const int link = tree_.find(name);
    if (link < 0) fail("it has no link named '" + name + "' (asked for as the " + role + ")");
    return link;
  }

  // Movable joints from `base` down to each link of its subtree.
  std::vector<int> movableDepths(int base, const std::vector<int>& below) const {
    std::vector<int> depth(static_cast<std::size_t>(tree_.size()), 0);
    for (int link : below) {
      if (link == base) continue;
      const UrdfTree::Node& node = tree_.node(link);
      depth[static_cast<std::size_t>(link)] = depth[static_cast<std::size_t>(node.parent)] + (isMovable(*node.joint) ? 1 : 0);
    }
    return depth;
  }

  std::string candidateTips(int base) const {
    const std::vector<int> below = tree_.subtree(base);
    const std::vector<int> depth = movableDepths(base, below);
    std::vector<std::string> names;
    for (int link : below)
      if (tree_.node(link).children.empty() && depth[static_cast<std::size_t>(link)] > 0) names.push_back(tree_.name(link));
    return names.empty() ? "none (no movable joint below the base)" : nameList(names);
  }

  // The only movable branch below the base, continued down a single line of fixed joints.
  int defaultTip(int base) const {
    const std::vector<int> below = tree_.subtree(base);
    const std::vector<int> depth = movableDepths(base, below);
    int deepest = base, movable = 0;
    for (int link : below) {
      const UrdfTree::Node& node = tree_.node(link);
      if (link == base) continue;
      if (isMovable(*node.joint)) ++movable;
      if (depth[static_cast<std::size_t>(link)] > depth[static_cast<std::size_t>(deepest)]) deepest = link;
    }
    if (deepest == base) {
      for (int link : below)
        if (link != base && isFreeJoint(*tree_.node(link).joint))
          fail("it has no movable joint below the base '" + tree_.name(base) + "' but joint '" + tree_.node(link).joint->name +
               "', which is " + detail::jointTypeName(tree_.node(link).joint->type) +
               " (a chain has revolute, continuous, prismatic and fixed joints; choose a base below it)");
      fail("it has no movable joint below the base '" + tree_.name(base) + "'");
    }
    // Every movable joint lies on the path to the deepest one, else the tree has branches.
    if (movable != depth[static_cast<std::size_t>(deepest)])
      fail("it has more than one movable branch below '" + tree_.name(base) + "'; name the tip link (--tip), one of: " +
           candidateTips(base));
    int tip = deepest;
    while (tree_.node(tip).children.size() == 1 && tree_.node(tree_.node(tip).children[0]).joint->type == urdf::Joint::FIXED)
      tip = tree_.node(tip).children[0];
    return tip;
  }

  template <typename Spec>
  void readJoint(const urdf::Joint& joint, const Pose& placement, Spec& spec) const {
    spec.name = joint.name;
    spec.link_name = joint.child_link_name;
    spec.type = joint.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    spec.rotation = placement.linear();
    spec.position = placement.translation();
    spec.axis = unitAxis(Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z));
    if (spec.axis.isZero(0.0)) fail("joint '" + joint.name + "' has a zero or non-finite axis");
    // urdfdom reads a missing effort or velocity as 0: no limit given.
    if (joint.limits && joint.limits->effort > 0) spec.effort = joint.limits->effort;
    if (joint.limits && joint.limits->velocity > 0) spec.velocity = joint.limits->velocity;
    if (joint.type != urdf::Joint::CONTINUOUS && joint.limits) {
      spec.lower = joint.limits->lower;
      spec.upper = joint.limits->upper;
      if (spec.lower == 0.0 && spec.upper == 0.0) {  // URDF's way of writing "no limits given"
        spec.lower = -std::numeric_limits<double>::infinity();
        spec.upper = std::numeric_limits<double>::infinity();
      }
    }
  }

  JointSpec jointSpec(const urdf::Joint& joint, const Pose& placement) const {
    if (joint.mimic) fail("joint '" + joint.name + "' mimics '" + joint.mimic->joint_name + "': mimic joints on the chain are not supported");
    JointSpec spec;
    readJoint(joint, placement, spec);
    return spec;
  }

  // A movable joint off the path, waiting to become a folded body once its parent body exists.
  struct PendingFold {
    const urdf::Joint* joint;
    int child;            // tree index of its child link
    int chain_link;
    int parent;           // folded index of the parent body, -1: the chain link
    Pose placement;       // joint origin in the parent body's frame
  };

  // Adds the rigid body made of `seeds` (links at poses in the body frame) and every link fixed
  // below them off the path. Movable joints met become pending folded bodies.
  void collect(const std::vector<std::pair<int, Pose>>& seeds, int chain_link, int folded_parent,
               std::vector<MassPart>& parts, std::vector<std::string>& merged) {
    std::vector<std::pair<int, Pose>> stack(seeds.rbegin(), seeds.rend());
    while (!stack.empty()) {
      const auto [index, pose] = stack.back();
      stack.pop_back();
      const urdf::Link& link = *tree_.node(index).link;
      merged.push_back(link.name);
      if (link.inertial) parts.push_back(massPart(link, pose));
      for (int child : tree_.node(index).children) {
        if (on_path_[static_cast<std::size_t>(child)]) continue;
        const urdf::Joint& joint = *tree_.node(child).joint;
        const Pose origin = pose * toPose(joint.parent_to_joint_origin_transform);
        if (isMovable(joint)) {
          pending_.push_back({&joint, child, chain_link, folded_parent, origin});
        } else {
          if (isFreeJoint(joint))
            warnings_.push_back("joint '" + joint.name + "' is " + detail::jointTypeName(joint.type) +
                                " and off the chain; its subtree is held rigid at the joint's origin");
          stack.emplace_back(child, origin);
        }
      }
    }
  }

  // Pending folds become folded bodies in the order met, so parents come before children.
  void foldPending(ChainSpec& spec) {
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      const PendingFold fold = pending_[k];  // copy: collect() appends to pending_
      FoldedJointSpec folded;
      readJoint(*fold.joint, fold.placement, folded);
      folded.chain_link = fold.chain_link;
      folded.parent = fold.parent;
      const int index = static_cast<int>(spec.folded.size());
      spec.folded.push_back(folded);
      std::vector<MassPart> parts;
      std::vector<std::string> merged;
      collect({{fold.child, Pose::Identity()}}, fold.chain_link, index, parts, merged);
      spec.folded[static_cast<std::size_t>(index)].link = combine(parts);
      spec.folded[static_cast<std::size_t>(index)].merged_links = std::move(merged);
    }
  }

  // One warning per folded subtree hanging from the chain, after the mimics are resolved.
  void warnAboutFolds(const ChainSpec& spec) {
    std::vector<int> below(spec.folded.size(), 0);  // movable joints below each folded joint
    for (std::size_t f = spec.folded.size(); f-- > 0;)
      if (spec.folded[f].parent >= 0) below[static_cast<std::size_t>(spec.folded[f].parent)] += 1 + below[f];
    for (std::size_t f = 0; f < spec.folded.size(); ++f) {
      const FoldedJointSpec& fold = spec.folded[f];
      if (fold.parent >= 0) continue;
      const int n = below[f];
      std::ostringstream text;
      text << "joint '" << fold.name << "' is off the chain";
      if (n) text << " (with " << n << (n == 1 ? " movable joint" : " movable joints") << " below it)";
      text << ": folded as a rigid body hanging from link '" << spec.joints[static_cast<std::size_t>(fold.chain_link)].link_name
           << "' at position " << fold.value << "; move it with Chain::setFoldedJoint (gravcomp-eval --folded)";
      warnings_.push_back(text.str());
    }
  }

  // A folded mimic joint follows its master; a mimic of a mimic follows the first master that is
  // set on its own. A master on the chain would make the folded body move with q, which a folded
  // body cannot: refused. So are loops of mimics.
  void resolveMimics(ChainSpec& spec) {
    std::unordered_map<std::string, int> folded_index;
    for (std::size_t f = 0; f < spec.folded.size(); ++f) folded_index.emplace(spec.folded[f].name, static_cast<int>(f));
    std::unordered_set<std::string> chain_joints;
    for (const JointSpec& joint : spec.joints) chain_joints.insert(joint.name);
    enum State { kOpen, kVisiting, kDone };
    std::vector<State> state(spec.folded.size(), kOpen);
    for (std::size_t start = 0; start < spec.folded.size(); ++start) {
      // Follow masters until a joint that is resolved already or set on its own.
      std::vector<int> trail;
      for (int k = static_cast<int>(start); state[static_cast<std::size_t>(k)] != kDone;) {
        if (state[static_cast<std::size_t>(k)] == kVisiting) fail("mimic joints form a loop through '" + spec.folded[static_cast<std::size_t>(k)].name + "'");
        state[static_cast<std::size_t>(k)] = kVisiting;
        trail.push_back(k);
        const urdf::Joint& joint = *pending_[static_cast<std::size_t>(k)].joint;
        if (!joint.mimic) break;
        const std::string& master = joint.mimic->joint_name;
        if (chain_joints.count(master))
          fail("joint '" + joint.name + "', off the chain, mimics '" + master +
               "' on the chain: its body would move with that joint, which a folded body cannot (choose another tip)");
        const auto found = folded_index.find(master);
        if (found == folded_index.end()) {
          warnings_.push_back("folded joint '" + joint.name + "' mimics '" + master +
                              "', which is not a movable joint below the chain; it is set on its own");
          break;
        }
        k = found->second;
      }
      // Back along the trail: each joint follows the next one's master.
      for (std::size_t t = trail.size(); t-- > 0;) {
        const auto k = static_cast<std::size_t>(trail[t]);
        FoldedJointSpec& joint = spec.folded[k];
        state[k] = kDone;
        const urdf::Joint& urdf_joint = *pending_[k].joint;
        const bool follows = urdf_joint.mimic && folded_index.count(urdf_joint.mimic->joint_name);
        if (!follows) {
          if (urdf_joint.mimic) joint.value = urdf_joint.mimic->offset;  // as if its absent master were at 0
          continue;
        }
        const int next = folded_index.at(urdf_joint.mimic->joint_name);
        const FoldedJointSpec& master = spec.folded[static_cast<std::size_t>(next)];
        const double multiplier = urdf_joint.mimic->multiplier, offset = urdf_joint.mimic->offset;
        if (master.mimic_of < 0) {
          joint.mimic_of = next;
          joint.multiplier = multiplier;
          joint.offset = offset;
        } else {
          joint.mimic_of = master.mimic_of;
          joint.multiplier = multiplier * master.multiplier;
          joint.offset = multiplier * master.offset + offset;
        }
        joint.value = joint.multiplier * spec.folded[static_cast<std::size_t>(joint.mimic_of)].value + joint.offset;
      }
    }
  }

  void checkMass(const urdf::Link& link) const {
    const urdf::Inertial& inertial = *link.inertial;
    if (!std::isfinite(inertial.mass)) fail("link '" + link.name + "': mass is not finite");
    if (inertial.mass < 0) fail("link '" + link.name + "': mass " + std::to_string(inertial.mass) + " kg is negative");
  }

  static Eigen::Matrix3d urdfInertia(const urdf::Inertial& inertial) {
    Eigen::Matrix3d inertia;
    inertia << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
        inertial.iyz, inertial.izz;
    return inertia;
  }

  MassPart massPart(const urdf::Link& link, const Pose& pose) {
    checkMass(link);
    const urdf::Inertial& inertial = *link.inertial;
    Eigen::Matrix3d inertia = urdfInertia(inertial);
    if (!inertia.allFinite()) fail("link '" + link.name + "': inertia holds a non-finite number");
    const std::string problem = inertiaProblem(inertia);
    if (!problem.empty()) {
      if (options_.strict) fail("link '" + link.name + "': inertia " + problem);
      const Eigen::Matrix3d repaired = nearestPhysicalInertia(inertia);
      const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(repaired).eigenvalues();
      std::ostringstream note;
      note << "link '" << link.name << "': inertia " << problem
           << "; gravity compensation does not use it, exactCompensation() and the Simbody harness use the nearest "
              "physical inertia (principal moments "
           << moments[0] << ", " << moments[1] << ", " << moments[2] << ")";
      warnings_.push_back(note.str());
      inertia = repaired;
    } else {
      inertia = nearestPhysicalInertia(inertia);  // rounding noise: repaired silently
    }
    const Pose frame = pose * toPose(inertial.origin);  // inertial frame in the body frame
    if (!frame.matrix().allFinite()) fail("link '" + link.name + "': inertial origin is not finite");
    return MassPart{inertial.mass, frame.translation(), frame.linear() * inertia * frame.linear().transpose()};
  }

  const urdf::ModelInterface& model_;
  std::string source_;
  const UrdfOptions& options_;
  UrdfTree tree_;
  std::vector<bool> on_path_;
  std::vector<PendingFold> pending_;
  std::vector<std::string> warnings_;
};

}  // namespace

std::shared_ptr<const urdf::ModelInterface> parseUrdfModel(const std::string& xml, const std::string& source) {
  if (xml.size() > kMaxUrdfBytes)
    throw UrdfError(printable("URDF " + source + " is larger than " + std::to_string(kMaxUrdfBytes >> 20) + " MiB: not read"));
  return detail::parseUrdfQuietly(xml, source);
}

ChainSpec specFromUrdfString(const std::string& xml, const UrdfOptions& options, const std::string& source) {
  const std::shared_ptr<const urdf::ModelInterface> model = parseUrdfModel(xml, source);
  return ChainBuilder(*model, source, options).build();
}

ChainSpec specFromUrdfFile(const std::string& path, const UrdfOptions& options) {
  return specFromUrdfString(detail::readUrdfFile(path), options, "'" + path + "'");
}

std::string readUrdfText(const std::string& path) {
  return detail::readUrdfFile(path);
}

}  // namespace gravcomp
