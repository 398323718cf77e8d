// Validation of ChainSpec, and the small non-template helpers of the core.

#include "gravcomp/chain_spec.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "gravcomp/chain.hpp"

namespace gravcomp {

const char* toString(Status status) noexcept {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::SizeMismatch: return "size mismatch";
    case Status::NonFiniteInput: return "non-finite input";
    case Status::NonFiniteResult: return "non-finite result (inputs too large)";
    case Status::BadIndex: return "bad index";
    case Status::BadValue: return "bad value";
  }
  return "unknown status";
}

namespace {
// Principal moments (ascending) and axes of a symmetric inertia.
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(const Eigen::Matrix3d& inertia) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (inertia + inertia.transpose()));
}
}  // namespace

std::string inertiaProblem(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite()) return "holds a non-finite number";
  const double scale = std::max(inertia.cwiseAbs().maxCoeff(), 1e-300);
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "is not symmetric";
  const Eigen::Vector3d moments = principal(inertia).eigenvalues();
  // Rounding noise in the file (or in the eigen-decomposition) is not a problem.
  const double tolerance = 1e-9 * std::max(moments.cwiseAbs().sum(), 1e-300);
  if (moments.minCoeff() < -tolerance) {
    std::ostringstream why;
    why << "has a negative principal moment " << moments.minCoeff();
    return why.str();
  }
  // Principal moments of a real body satisfy I_a + I_b >= I_c; ascending order: I1 + I2 >= I3.
  if (moments[0] + moments[1] < moments[2] - tolerance) {
    std::ostringstream why;
    why << "breaks the triangle inequality (principal moments " << moments[0] << ", " << moments[1] << ", "
        << moments[2] << ")";
    return why.str();
  }
  return {};
}

Eigen::Matrix3d nearestPhysicalInertia(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite()) return Eigen::Matrix3d::Zero();
  const auto solver = principal(inertia);
  Eigen::Vector3d moments = solver.eigenvalues();
  if (moments[0] >= 0.0 && moments[0] + moments[1] >= moments[2]) return inertia;
  moments = moments.cwiseMax(0.0);
  const double excess = moments[2] - moments[0] - moments[1];
  if (excess > 0.0) moments += Eigen::Vector3d(excess, excess, -excess) / 3.0;
  const Eigen::Matrix3d& axes = solver.eigenvectors();
  const Eigen::Matrix3d repaired = axes * moments.asDiagonal() * axes.transpose();
  return 0.5 * (repaired + repaired.transpose());
}

namespace {
std::string where(const std::string& kind, const std::string& name, const std::string& link_name, std::size_t index) {
  std::ostringstream out;
  out << kind << " '" << (name.empty() ? "#" + std::to_string(index) : name) << "' (link '" << link_name << "')";
  return out.str();
}

// The checks a chain joint and a folded joint share; `fail` throws.
template <typename Joint, typename Fail>
void validateJoint(const Joint& joint, const Fail& fail) {
  if (joint.type != JointType::Revolute && joint.type != JointType::Prismatic)
    fail("unsupported joint type (revolute or prismatic only)");
  if (!joint.rotation.allFinite() || !joint.position.allFinite()) fail("placement holds a non-finite number");
  const double orthogonality =
      (joint.rotation.transpose() * joint.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-9 || joint.rotation.determinant() < 0) fail("placement rotation is not a proper rotation matrix");
  if (!joint.axis.allFinite()) fail("axis holds a non-finite number");
  if (joint.axis.cwiseAbs().maxCoeff() == 0.0) fail("axis is zero");
  const MassProperties& link = joint.link;
  if (!std::isfinite(link.mass)) fail("mass is not finite");
  if (link.mass < 0) fail("mass " + std::to_string(link.mass) + " kg is negative");
  if (!link.com.allFinite()) fail("centre of mass holds a non-finite number");
  const std::string inertia = inertiaProblem(link.inertia);
  if (!inertia.empty()) fail("inertia " + inertia);
  if (std::isnan(joint.lower) || std::isnan(joint.upper)) fail("a joint limit is NaN");
  if (joint.lower > joint.upper) fail("lower limit is above the upper limit");
  if (!(joint.effort > 0) || !(joint.velocity > 0)) fail("effort and velocity limits must be positive (infinity: none)");
}
}  // namespace

Eigen::Vector3d unitAxis(const Eigen::Vector3d& axis) {
  const double largest = axis.cwiseAbs().maxCoeff();  // scale first: 1e308 components would overflow
  if (!(largest > 0.0) || !std::isfinite(largest)) return Eigen::Vector3d::Zero();
  return (axis / largest).normalized();
}

void validate(const ChainSpec& spec) {
  if (spec.joints.empty()) throw ModelError("the chain has no movable joints");
  for (std::size_t i = 0; i < spec.joints.size(); ++i) {
    const JointSpec& joint = spec.joints[i];
    validateJoint(joint, [&](const std::string& what) {
      throw ModelError(where("joint", joint.name, joint.link_name, i) + ": " + what);
    });
  }
  const int n = static_cast<int>(spec.joints.size());
  for (std::size_t f = 0; f < spec.folded.size(); ++f) {
    const FoldedJointSpec& joint = spec.folded[f];
    const auto fail = [&](const std::string& what) {
      throw ModelError(where("folded joint", joint.name, joint.link_name, f) + ": " + what);
    };
    validateJoint(joint, fail);
    const int index = static_cast<int>(f);
    if (joint.chain_link < 0 || joint.chain_link >= n) fail("hangs from chain link " + std::to_string(joint.chain_link) + ", which does not exist");
    if (joint.parent >= index) fail("its parent body must come before it in the list");
    if (joint.parent >= 0 && spec.folded[static_cast<std::size_t>(joint.parent)].chain_link != joint.chain_link)
      fail("hangs from a folded body of another chain link");
    if (joint.mimic_of >= static_cast<int>(spec.folded.size()) || joint.mimic_of == index) fail("mimics a joint that is not folded");
    if (joint.mimic_of >= 0 && spec.folded[static_cast<std::size_t>(joint.mimic_of)].mimic_of >= 0)
      fail("mimics a joint that is itself a mimic (give the first master)");
    if (!std::isfinite(joint.value) || !std::isfinite(joint.multiplier) || !std::isfinite(joint.offset))
      fail("position or mimic factors are not finite");
  }
  if (!spec.tool_point.allFinite()) throw ModelError("tool point holds a non-finite number");
}

Eigen::Matrix3d rotationTakingAxisToZ(const Eigen::Vector3d& unit_axis) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d cross = unit_axis.cross(z);
  const double sine = cross.norm(), cosine = unit_axis.dot(z);
  // Only an axis exactly along +-z needs a special case; Rodrigues stays accurate for tiny sines.
  if (sine == 0.0) return cosine > 0 ? Eigen::Matrix3d::Identity() : Eigen::Matrix3d(Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal());
  // R = c I + s [k]x + (1 - c) k k^T about k = axis x z, exact for the coordinate axes.
  const Eigen::Vector3d k = cross / sine;
  Eigen::Matrix3d k_hat;
  k_hat << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return cosine * Eigen::Matrix3d::Identity() + sine * k_hat + (1.0 - cosine) * k * k.transpose();
}

void checkJointCount(int expected, int found) {
  if (expected != found)
    throw ModelError("the chain has " + std::to_string(found) + " movable joints but the model is fixed at N = " +
                     std::to_string(expected));
}

}  // namespace gravcomp
