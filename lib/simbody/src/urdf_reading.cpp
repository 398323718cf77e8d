// The harness's own reading of urdfdom's model (see urdf_reading.hpp): deliberately not the
// loader's code, nor the core's.

#include "urdf_reading.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>

#include "gravcomp/urdf.hpp"

namespace gravcomp::simbody::detail {

void failOnUrdf(const std::string& source, const std::string& what) {
  throw HarnessError(printable("harness: URDF " + source + ": " + what));
}

bool turnsOrSlides(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
    case urdf::Joint::PRISMATIC: return true;
    default: return false;
  }
}

SimTK::UnitVec3 jointAxis(const urdf::Joint& joint, const std::string& source) {
  const double length = std::hypot(joint.axis.x, joint.axis.y, joint.axis.z);  // scales before squaring
  if (!(length > 0.0) || !std::isfinite(length)) failOnUrdf(source, "joint '" + joint.name + "' has a zero or non-finite axis");
  // Simbody's UnitVec3 normalizes again, harmlessly: the vector is unit length already.
  return SimTK::UnitVec3(SimTK::Vec3(joint.axis.x / length, joint.axis.y / length, joint.axis.z / length));
}

namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

// One Jacobi rotation in the (p, r) plane that zeroes a[p][r]: a = J^T a J and axes = axes J,
// so that a stays axes^T * original * axes.
void jacobiRotate(Matrix& a, Matrix& axes, int p, int r) {
  const double theta = (a[r][r] - a[p][p]) / (2.0 * a[p][r]);
  // The smaller root of t^2 + 2 theta t - 1 = 0, with no overflow for a huge theta.
  const double t = std::isinf(theta * theta) ? 0.5 / theta
                                             : (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
  const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
  for (int k = 0; k < 3; ++k) {  // columns p and r: a J
    const double kp = a[k][p], kr = a[k][r];
    a[k][p] = c * kp - s * kr;
    a[k][r] = s * kp + c * kr;
    const double vp = axes[k][p], vr = axes[k][r];
    axes[k][p] = c * vp - s * vr;
    axes[k][r] = s * vp + c * vr;
  }
  for (int k = 0; k < 3; ++k) {  // rows p and r: J^T (a J)
    const double pk = a[p][k], rk = a[r][k];
    a[p][k] = c * pk - s * rk;
    a[r][k] = s * pk + c * rk;
  }
  a[p][r] = a[r][p] = 0.0;
}

}  // namespace

SimTK::Mat33 physicalInertia(const SimTK::Mat33& inertia) {
  Matrix a{}, axes{};
  double size = 0.0;
  for (int i = 0; i < 3; ++i) {
    axes[i][i] = 1.0;
    for (int j = 0; j < 3; ++j) {
      a[i][j] = 0.5 * (inertia[i][j] + inertia[j][i]);
      size = std::max(size, std::abs(a[i][j]));
    }
  }
  for (int sweep = 0; sweep < 60 && size > 0.0; ++sweep) {
    if (std::max({std::abs(a[0][1]), std::abs(a[0][2]), std::abs(a[1][2])}) <= 1e-18 * size) break;
    for (const auto& [p, r] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}})
      if (a[p][r] != 0.0) jacobiRotate(a, axes, p, r);
  }
  std::array<double, 3> moments{a[0][0], a[1][1], a[2][2]};
  const int largest = static_cast<int>(std::max_element(moments.begin(), moments.end()) - moments.begin());
  const double sum = moments[0] + moments[1] + moments[2];
  if (*std::min_element(moments.begin(), moments.end()) >= 0.0 && 2.0 * moments[largest] <= sum) return inertia;
  for (double& moment : moments) moment = std::max(moment, 0.0);
  const double excess = 2.0 * moments[largest] - (moments[0] + moments[1] + moments[2]);  // largest - the other two
  if (excess > 0.0)
    for (int k = 0; k < 3; ++k) moments[k] += (k == largest ? -excess : excess) / 3.0;
  Matrix repaired{};  // axes * diag(moments) * axes^T, symmetric by construction
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) repaired[i][j] += axes[i][k] * moments[k] * axes[j][k];
      repaired[j][i] = repaired[i][j];
    }
  return SimTK::Mat33(repaired[0][0], repaired[0][1], repaired[0][2], repaired[1][0], repaired[1][1], repaired[1][2],
                      repaired[2][0], repaired[2][1], repaired[2][2]);
}

namespace {

urdf::LinkConstSharedPtr namedLink(const urdf::ModelInterface& model, const std::string& name, const char* role,
                                   const std::string& source) {
  urdf::LinkConstSharedPtr link = model.getLink(name);
  if (!link) failOnUrdf(source, "it has no link named '" + name + "' (asked for as the " + role + ")");
  return link;
}

// Without a tip: the link below the base with the most movable joints above it (the loader has
// refused a tree with more than one movable branch, so that is the branch's end).
urdf::LinkConstSharedPtr deepestMovableLink(const urdf::LinkConstSharedPtr& base) {
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> open{{base, 0}};
  std::pair<urdf::LinkConstSharedPtr, int> deepest{base, 0};
  while (!open.empty()) {
    const auto [link, movable] = open.back();
    open.pop_back();
    if (movable > deepest.second) deepest = {link, movable};
    for (std::size_t c = 0; c < link->child_links.size(); ++c)
      open.emplace_back(link->child_links[c], movable + (turnsOrSlides(*link->child_joints[c]) ? 1 : 0));
  }
  return deepest.first;
}

// Every movable joint below `top` (its own joint not counted) that is not on the chain.
std::vector<urdf::JointConstSharedPtr> movableJointsOffChain(const urdf::LinkConstSharedPtr& top,
                                                             const std::vector<std::string>& chain_joints) {
  const std::set<std::string> on_chain(chain_joints.begin(), chain_joints.end());
  std::vector<urdf::JointConstSharedPtr> found;
  std::vector<urdf::LinkConstSharedPtr> open{top};
  while (!open.empty()) {
    const urdf::LinkConstSharedPtr link = open.back();
    open.pop_back();
    for (std::size_t c = 0; c < link->child_links.size(); ++c) {
      const urdf::JointConstSharedPtr& joint = link->child_joints[c];
      if (turnsOrSlides(*joint) && !on_chain.count(joint->name)) found.push_back(joint);
      open.push_back(link->child_links[c]);
    }
  }
  return found;
}

// A folded joint's position: the caller's, else its master's through each mimic's
// multiplier and offset (a master that is not folded counts as 0), else 0.
double foldedPosition(const std::string& name, const std::map<std::string, urdf::JointConstSharedPtr>& folded,
                      const std::map<std::string, double>& requested, const std::string& source) {
  double scale = 1.0, shift = 0.0;
  std::string at = name;
  for (std::size_t steps = 0; steps <= folded.size(); ++steps) {
    if (const auto set = requested.find(at); set != requested.end()) return scale * set->second + shift;
    const urdf::Joint& joint = *folded.at(at);
    if (!joint.mimic) return shift;
    shift += scale * joint.mimic->offset;
    if (!folded.count(joint.mimic->joint_name)) return shift;
    scale *= joint.mimic->multiplier;
    at = joint.mimic->joint_name;
  }
  failOnUrdf(source, "mimic joints form a loop through '" + name + "'");
}

}  // namespace

HarnessChain chooseChain(const urdf::ModelInterface& model, const ChainChoice& choice, const std::string& source) {
  HarnessChain chain;
  const urdf::LinkConstSharedPtr base = choice.base.empty() ? model.getRoot() : namedLink(model, choice.base, "base", source);
  if (!base) failOnUrdf(source, "it has no root link");
  const urdf::LinkConstSharedPtr tip = choice.tip.empty() ? deepestMovableLink(base) : namedLink(model, choice.tip, "tip", source);
  chain.base = base->name;
  chain.tip = tip->name;
  urdf::LinkConstSharedPtr first_body;  // the child of the first chain joint
  for (urdf::LinkConstSharedPtr link = tip; link != base; link = link->getParent()) {
    if (!link) failOnUrdf(source, "the tip '" + chain.tip + "' is not below the base '" + chain.base + "'");
    chain.path.push_back(link->name);
    if (turnsOrSlides(*link->parent_joint)) {
      chain.joints.push_back(link->parent_joint->name);
      first_body = link;
    }
  }
  chain.path.push_back(base->name);
  std::reverse(chain.joints.begin(), chain.joints.end());
  if (chain.joints.empty()) failOnUrdf(source, "there is no movable joint between the base '" + chain.base + "' and the tip '" + chain.tip + "'");

  std::map<std::string, urdf::JointConstSharedPtr> folded;
  for (const urdf::JointConstSharedPtr& joint : movableJointsOffChain(first_body, chain.joints)) folded.emplace(joint->name, joint);
  for (const auto& [name, value] : choice.folded) {
    const auto joint = folded.find(name);
    if (joint == folded.end())
      failOnUrdf(source, "'" + name + "' is not a movable joint off the chain (folded joints: " + std::to_string(folded.size()) + ")");
    if (joint->second->mimic && folded.count(joint->second->mimic->joint_name))
      failOnUrdf(source, "folded joint '" + name + "' is a mimic joint; set its master instead");
    if (!std::isfinite(value)) failOnUrdf(source, "folded joint '" + name + "' has a non-finite position");
  }
  for (const auto& [name, joint] : folded) chain.folded[name] = foldedPosition(name, folded, choice.folded, source);
  return chain;
}

}  // namespace gravcomp::simbody::detail
