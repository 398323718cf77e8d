#pragma once
// Shared set-up for the gravcomp benchmarks: the benchmark robots (seeded random URDF chains and
// the RAVEN II left arm), the pool of configurations every implementation is timed on, and the
// agreement check that must pass before anything is timed.
//
// Eigen and the standard library only; Simbody stays behind gravcomp/simbody/harness.hpp.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain_spec.hpp"
#include "random_urdf.hpp"  // lib/testing: the seeded random URDF generator

namespace gravcomp::bench {

/// Configurations per pool; a power of two so the timed loops cycle with a mask.
inline constexpr int kPoolSize = 256;
inline constexpr int kPoolMask = kPoolSize - 1;
static_assert((kPoolSize & kPoolMask) == 0, "kPoolSize must be a power of two");

/// Gravity of every case: Simbody's harness pulls along Ground's -z and its "still" base is
/// Ground, so the apparent gravity in B is (0, 0, -9.81) for all three implementations.
inline const Eigen::Vector3d kGravity(0.0, 0.0, -gravcomp::kStandardGravity);

inline std::string num(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

/// Stops the program before any timing; a wrong comparison must never be timed.
[[noreturn]] inline void abortBench(const std::string& message) {
  std::fprintf(stderr, "\ngravcomp bench: ABORTED BEFORE TIMING: %s\n", message.c_str());
  std::fflush(stderr);
  std::exit(2);
}

/// The largest max|a - ref| / max(1, max|ref|) any disagreement() call has seen.
inline double& worstRelativeError() {
  static double worst = 0.0;
  return worst;
}

/// docs/design.md §2: max_i |a_i - ref_i| <= tol * max(1, max_i |ref_i|). Empty string when they agree.
inline std::string disagreement(const Eigen::VectorXd& a, const Eigen::VectorXd& ref, double tolerance = 1e-9) {
  if (a.size() != ref.size()) return "sizes " + std::to_string(a.size()) + " vs " + std::to_string(ref.size());
  if (!a.allFinite() || !ref.allFinite()) return "non-finite torques";
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  const double error = (a - ref).cwiseAbs().maxCoeff();
  worstRelativeError() = std::max(worstRelativeError(), error / scale);
  if (error <= tolerance * scale) return {};
  std::string text = "max |a - ref| = " + num(error) + " > " + num(tolerance) + " * " + num(scale) + "\n    a   =";
  for (Eigen::Index i = 0; i < a.size(); ++i) text += " " + num(a[i]);
  text += "\n    ref =";
  for (Eigen::Index i = 0; i < ref.size(); ++i) text += " " + num(ref[i]);
  return text;
}

/// Removes the generator's fixed side branches (joint "sensor_mount<i>" and link "sensor<i>").
/// KDL::Tree::getChain keeps only the root-to-tip path, so with them KDL's chain would be a
/// different (lighter) robot than the tree Simbody and gravcomp see. Everything else stays,
/// including the massive links on fixed joints inside the chain.
inline std::string withoutSideBranches(std::string xml) {
  auto erase_block = [&xml](const std::string& open, const std::string& close) {
    int erased = 0;
    for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at)) {
      const std::size_t end = xml.find(close, at);
      if (end == std::string::npos) abortBench("malformed generated URDF: no '" + close + "' after '" + open + "'");
      const std::size_t line_start = xml.rfind('\n', at);
      const std::size_t from = line_start == std::string::npos ? at : line_start + 1;
      std::size_t to = end + close.size();
      if (to < xml.size() && xml[to] == '\n') ++to;
      xml.erase(from, to - from);
      at = from;
      ++erased;
    }
    return erased;
  };
  const int joints = erase_block("<joint name=\"sensor_mount", "</joint>");
  const int links = erase_block("<link name=\"sensor", "</link>");
  if (joints != links) abortBench("stripping side branches removed " + std::to_string(joints) + " joints but " +
                                  std::to_string(links) + " links");
  if (xml.find("sensor") != std::string::npos) abortBench("a side branch survived stripping");
  return xml;
}

/// One benchmark robot.
struct Robot {
  std::string label;      ///< "random" or "raven"
  int n = 0;              ///< movable joints
  std::string urdf_path;  ///< the file all three implementations load
  std::string tip;        ///< the chain's tip link (KDL getChain(root, tip), gravcomp/Simbody tip)
  unsigned seed = 0;      ///< generator seed (random robots) and pool seed
};

/// The one seed of every random robot. The generator draws joint after joint, so with one seed
/// the n-joint robot is the first n joints of the 50-joint one (then the fixed 'tool' link): the
/// robots are nested, and the cost in N is measured on the same joints, not on a new mix of joint
/// types (a prismatic joint needs no sin/cos) for every N.
inline constexpr unsigned kRandomSeed = 20240711u;

/// Writes the seeded random chain with n movable joints (side branches stripped) to dir.
inline Robot randomRobot(int n, const std::string& dir) {
  Robot robot;
  robot.label = "random";
  robot.n = n;
  robot.seed = kRandomSeed;
  gravcomp::testing::RandomUrdfGenerator generator(robot.seed);
  gravcomp::testing::RandomUrdf urdf = generator.make(n);
  urdf.xml = withoutSideBranches(urdf.xml);
  // The generator always ends with: <joint name="tool_mount" type="fixed"> ... <link name="tool"/>.
  if (urdf.xml.find("<joint name=\"tool_mount\" type=\"fixed\">") == std::string::npos ||
      urdf.xml.find("<link name=\"tool\"/>") == std::string::npos)
    abortBench("the random URDF no longer ends in a fixed 'tool' link; update bench_support.hpp");
  robot.tip = "tool";
  robot.urdf_path = gravcomp::testing::RandomUrdfGenerator::write(urdf, dir + "/random_n" + std::to_string(n) + ".urdf");
  return robot;
}

/// kPoolSize configurations inside the joint limits (continuous joints: [-pi, pi]). Each
/// configuration has its own generator, so nested robots get nested configurations too.
inline std::vector<Eigen::VectorXd> configurationPool(const ChainSpec& spec, unsigned seed) {
  std::vector<Eigen::VectorXd> pool;
  const int n = static_cast<int>(spec.joints.size());
  for (int k = 0; k < kPoolSize; ++k) {
    std::mt19937 rng(seed * 7919u + static_cast<unsigned>(k));
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) {
      const JointSpec& joint = spec.joints[static_cast<std::size_t>(i)];
      double lo = joint.lower, hi = joint.upper;
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
        lo = -3.14159265358979323846;
        hi = 3.14159265358979323846;
      }
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    pool.push_back(q);
  }
  return pool;
}

/// kPoolSize configurations along a smooth trajectory sampled at 1 kHz, as a controller sees them:
/// each joint swings sinusoidally (0.5..2 Hz) about a random centre, within its limits. Consecutive
/// configurations differ little, so data-dependent branches (in libm's sin/cos, say) repeat, as
/// they do in a real control loop; the random pool above defeats the branch predictor instead
/// once kPoolSize * N outcomes are more than it can remember.
inline std::vector<Eigen::VectorXd> trajectoryPool(const ChainSpec& spec, unsigned seed) {
  constexpr double kPi = 3.14159265358979323846;
  const int n = static_cast<int>(spec.joints.size());
  std::mt19937 rng(seed * 104729u + 5u);
  Eigen::VectorXd centre(n), amplitude(n), frequency(n), phase(n);
  for (int i = 0; i < n; ++i) {
    const JointSpec& joint = spec.joints[static_cast<std::size_t>(i)];
    double lo = joint.lower, hi = joint.upper;
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
      lo = -kPi;
      hi = kPi;
    }
    const double half = 0.5 * (hi - lo);
    amplitude[i] = 0.2 * half;
    centre[i] = std::uniform_real_distribution<double>(lo + amplitude[i], hi - amplitude[i])(rng);
    frequency[i] = std::uniform_real_distribution<double>(0.5, 2.0)(rng);
    phase[i] = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
  }
  std::vector<Eigen::VectorXd> pool;
  for (int k = 0; k < kPoolSize; ++k) {
    const double t = 1e-3 * k;
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = centre[i] + amplitude[i] * std::sin(2 * kPi * frequency[i] * t + phase[i]);
    pool.push_back(q);
  }
  return pool;
}

}  // namespace gravcomp::bench
