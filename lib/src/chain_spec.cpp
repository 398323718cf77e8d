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

std::string inertiaProblem(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite()) return "holds a non-finite number";
  const double scale = std::max(inertia.cwiseAbs().maxCoeff(), 1e-300);
  const double tolerance = 1e-9 * scale;
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > tolerance) return "is not symmetric";
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  if (moments.minCoeff() < -tolerance) {
    std::ostringstream why;
    why << "has a negative principal moment " << moments.minCoeff();
    return why.str();
  }
  // Principal moments of a real body satisfy I_a + I_b >= I_c.
  for (int c = 0; c < 3; ++c) {
    if (moments[(c + 1) % 3] + moments[(c + 2) % 3] < moments[c] - tolerance) {
      std::ostringstream why;
      why << "breaks the triangle inequality (principal moments " << moments[0] << ", " << moments[1]
          << ", " << moments[2] << ")";
      return why.str();
    }
  }
  return {};
}

namespace {
std::string where(const JointSpec& joint, std::size_t index) {
  std::ostringstream out;
  out << "joint '" << (joint.name.empty() ? "#" + std::to_string(index) : joint.name) << "' (link '"
      << joint.link_name << "')";
  return out.str();
}

void fail(const JointSpec& joint, std::size_t index, const std::string& what) {
  throw ModelError(where(joint, index) + ": " + what);
}
}  // namespace

void validate(const ChainSpec& spec) {
  if (spec.joints.empty()) throw ModelError("the chain has no movable joints");
  for (std::size_t i = 0; i < spec.joints.size(); ++i) {
    const JointSpec& joint = spec.joints[i];
    if (joint.type != JointType::Revolute && joint.type != JointType::Prismatic)
      fail(joint, i, "unsupported joint type (revolute or prismatic only)");
    if (!joint.rotation.allFinite() || !joint.position.allFinite())
      fail(joint, i, "placement holds a non-finite number");
    const double orthogonality = (joint.rotation.transpose() * joint.rotation - Eigen::Matrix3d::Identity())
                                     .cwiseAbs().maxCoeff();
    if (orthogonality > 1e-9 || joint.rotation.determinant() < 0)
      fail(joint, i, "placement rotation is not a proper rotation matrix");
    if (!joint.axis.allFinite()) fail(joint, i, "axis holds a non-finite number");
    if (joint.axis.norm() < 1e-12) fail(joint, i, "axis is zero");
    const MassProperties& link = joint.link;
    if (!std::isfinite(link.mass)) fail(joint, i, "mass is not finite");
    if (link.mass < 0) fail(joint, i, "mass " + std::to_string(link.mass) + " kg is negative");
    if (!link.com.allFinite()) fail(joint, i, "centre of mass holds a non-finite number");
    const std::string inertia = inertiaProblem(link.inertia);
    if (!inertia.empty()) fail(joint, i, "inertia " + inertia);
    if (std::isnan(joint.lower) || std::isnan(joint.upper)) fail(joint, i, "a joint limit is NaN");
    if (joint.lower > joint.upper) fail(joint, i, "lower limit is above the upper limit");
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
