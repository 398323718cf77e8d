// gravcomp's URDF loader and compensation against Orocos KDL (kdl_parser + ChainDynParam and
// TreeIdSolver_RNE) on seeded random URDFs: 1..20 movable joints (revolute, continuous,
// prismatic) with random origins and non-normalized axes, full random inertias with random
// inertial frames, interleaved fixed joints carrying mass, and fixed side branches.
//
// KDL's JntToGravity returns the torques the joints must deliver to hold the pose against the
// gravity vector given to ChainDynParam: the same sign as gravcomp's G (checked on a pendulum).
// KDL::Tree::getChain keeps only the root-to-tip path, so side branches are compared against
// TreeIdSolver_RNE on the whole tree, and ChainDynParam against the same URDF without them.
//
// Seed: GRAVCOMP_KDL_SEED=<n> in the environment overrides the default.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"

namespace {

using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;
constexpr double kPi = 3.14159265358979323846;

std::string num(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

::testing::AssertionResult agreeRelative(const Eigen::VectorXd& tau, const Eigen::VectorXd& ref, double tolerance = 1e-9) {
  if (tau.size() != ref.size()) return ::testing::AssertionFailure() << "sizes " << tau.size() << " vs " << ref.size();
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  const double error = (tau - ref).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure() << "max error " << num(error) << " > " << tolerance << " * " << num(scale)
                                               << "\n  gravcomp =";
  for (Eigen::Index i = 0; i < tau.size(); ++i) failure << " " << num(tau[i]);
  failure << "\n  KDL      =";
  for (Eigen::Index i = 0; i < ref.size(); ++i) failure << " " << num(ref[i]);
  return failure;
}

unsigned baseSeed() {
  const char* env = std::getenv("GRAVCOMP_KDL_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20240611u;
}

// --- a random URDF -------------------------------------------------------------------------------
struct RandomRobot {
  std::string with_branches;     // the full tree
  std::string without_branches;  // the same with every side branch removed
  std::string tip;
  std::vector<std::string> movable;  // movable joint names, root to tip
  std::map<std::string, std::pair<double, double>> range;  // sampling range per movable joint
  bool has_branches = false;
};

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  RandomRobot make() {
    RandomRobot robot;
    std::ostringstream full, bare;
    const std::string header = "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n<link name=\"base\"/>\n";
    full << header;
    bare << header;
    auto both = [&](const std::string& text) { full << text; bare << text; };
    auto branchOnly = [&](const std::string& text) { full << text; robot.has_branches = true; };

    if (chance(0.3)) branchOnly(sideBranch("base", "root_side"));  // hangs off the base: ignored by both
    const int n = std::uniform_int_distribution<int>(1, 20)(rng_);
    std::string current = "base";
    for (int k = 0; k < n; ++k) {
      const int fixed_before = chance(0.4) ? std::uniform_int_distribution<int>(1, 2)(rng_) : 0;
      for (int f = 0; f < fixed_before; ++f) {
        const std::string child = "fix" + std::to_string(k) + "_" + std::to_string(f);
        both(fixedJoint(current, child) + link(child, 0.8));
        if (chance(0.2)) branchOnly(sideBranch(child, child + "_side"));
        current = child;
      }
      const std::string name = "j" + std::to_string(k);
      const std::string child = "link" + std::to_string(k);
      both(movableJoint(name, current, child, robot) + link(child, 0.85));
      robot.movable.push_back(name);
      if (chance(0.35)) branchOnly(sideBranch(child, child + "_side"));
      current = child;
    }
    if (chance(0.5)) {
      both(fixedJoint(current, "tool") + link("tool", 0.5));
      current = "tool";
    }
    robot.tip = current;
    full << "</robot>\n";
    bare << "</robot>\n";
    robot.with_branches = full.str();
    robot.without_branches = bare.str();
    return robot;
  }

  std::mt19937& rng() { return rng_; }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::string xyz(double extent) { return num(uniform(-extent, extent)) + " " + num(uniform(-extent, extent)) + " " + num(uniform(-extent, extent)); }
  std::string rpy() { return num(uniform(-kPi, kPi)) + " " + num(uniform(-kPi / 2, kPi / 2)) + " " + num(uniform(-kPi, kPi)); }
  std::string origin(double extent) { return "<origin xyz=\"" + xyz(extent) + "\" rpy=\"" + rpy() + "\"/>"; }

  // A physical inertia: principal moments from second moments (a, b, c >= 0), turned randomly.
  std::string inertia(double mass) {
    const double a = uniform(0.001, 0.05), b = uniform(0.001, 0.05), c = uniform(0.001, 0.05);
    const Eigen::Vector3d moments = mass * Eigen::Vector3d(b + c, a + c, a + b);
    Eigen::Quaterniond turn(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    turn.normalize();
    const Eigen::Matrix3d r = turn.toRotationMatrix();
    const Eigen::Matrix3d i = r * moments.asDiagonal() * r.transpose();
    return "<inertia ixx=\"" + num(i(0, 0)) + "\" ixy=\"" + num(i(0, 1)) + "\" ixz=\"" + num(i(0, 2)) + "\" iyy=\"" +
           num(i(1, 1)) + "\" iyz=\"" + num(i(1, 2)) + "\" izz=\"" + num(i(2, 2)) + "\"/>";
  }

  std::string link(const std::string& name, double p_massive) {
    if (!chance(p_massive)) return "<link name=\"" + name + "\"/>\n";
    const double mass = uniform(0.05, 5.0);
    return "<link name=\"" + name + "\"><inertial>" + origin(0.4) + "<mass value=\"" + num(mass) + "\"/>" + inertia(mass) +
           "</inertial></link>\n";
  }

  std::string fixedJoint(const std::string& parent, const std::string& child) {
    return "<joint name=\"" + child + "_weld\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child + "\"/>" +
           origin(0.5) + "</joint>\n";
  }

  // One or two fixed links hanging off `parent`, with mass.
  std::string sideBranch(const std::string& parent, const std::string& name) {
    std::string out = fixedJoint(parent, name) + link(name, 0.9);
    if (chance(0.5)) out += fixedJoint(name, name + "_end") + link(name + "_end", 0.9);
    return out;
  }

  std::string movableJoint(const std::string& name, const std::string& parent, const std::string& child, RandomRobot& robot) {
    static const char* kTypes[] = {"revolute", "continuous", "prismatic"};
    const std::string type = kTypes[std::uniform_int_distribution<int>(0, 2)(rng_)];
    Eigen::Vector3d axis;
    do axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    while (axis.norm() < 0.2);
    axis *= uniform(0.3, 3.0) / axis.norm();  // not normalized
    std::string out = "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
                      "\"/>" + origin(0.5) + "<axis xyz=\"" + num(axis.x()) + " " + num(axis.y()) + " " + num(axis.z()) + "\"/>";
    if (type == "revolute") {
      const double lo = uniform(-3.0, -0.5), hi = uniform(0.5, 3.0);
      out += "<limit lower=\"" + num(lo) + "\" upper=\"" + num(hi) + "\" effort=\"10\" velocity=\"1\"/>";
      robot.range[name] = {lo, hi};
    } else if (type == "prismatic") {
      const double lo = uniform(-1.0, -0.1), hi = uniform(0.1, 1.0);
      out += "<limit lower=\"" + num(lo) + "\" upper=\"" + num(hi) + "\" effort=\"10\" velocity=\"1\"/>";
      robot.range[name] = {lo, hi};
    } else {
      robot.range[name] = {-2 * kPi, 2 * kPi};
    }
    return out + "</joint>\n";
  }

  std::mt19937 rng_;
};

// KDL joint names of a chain's movable joints, in JntArray order.
std::vector<std::string> movableNames(const KDL::Chain& chain) {
  std::vector<std::string> names;
  for (const KDL::Segment& segment : chain.segments)
    if (segment.getJoint().getType() != KDL::Joint::None) names.push_back(segment.getJoint().getName());
  return names;
}

// Gravity torques of a whole KDL tree (side branches included), in the order of `names`.
Eigen::VectorXd treeGravity(const KDL::Tree& tree, const std::vector<std::string>& names, const Eigen::VectorXd& q,
                            const Eigen::Vector3d& g) {
  std::map<std::string, unsigned> index;
  for (const auto& [segment_name, element] : tree.getSegments()) {
    const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
    if (joint.getType() != KDL::Joint::None) index[joint.getName()] = GetTreeElementQNr(element);
  }
  const unsigned nj = tree.getNrOfJoints();
  KDL::JntArray q_tree(nj), zero(nj), torques(nj);
  for (std::size_t i = 0; i < names.size(); ++i) q_tree(index.at(names[i])) = q[static_cast<Eigen::Index>(i)];
  KDL::TreeIdSolver_RNE solver(tree, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::WrenchMap no_wrenches;
  EXPECT_GE(solver.CartToJnt(q_tree, zero, zero, no_wrenches, torques), 0);
  Eigen::VectorXd out(static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) out[static_cast<Eigen::Index>(i)] = torques(index.at(names[i]));
  return out;
}

Eigen::VectorXd chainGravity(const KDL::Chain& chain, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  KDL::ChainDynParam dyn(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::JntArray q_kdl(chain.getNrOfJoints()), out(chain.getNrOfJoints());
  for (unsigned i = 0; i < chain.getNrOfJoints(); ++i) q_kdl(i) = q[i];
  EXPECT_GE(dyn.JntToGravity(q_kdl, out), 0);
  return out.data;
}

Eigen::VectorXd gravcompTorques(const DynChain& chain, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
  Eigen::VectorXd tau(chain.size());
  EXPECT_EQ(gravcomp::compensation(chain, ws, q, g, tau), gravcomp::Status::Ok);
  return tau;
}

// ================================================================================================

TEST(KdlCrossCheck, PendulumSignConvention) {
  // A 2 kg point-like mass 0.5 m along x from a joint about y, gravity -z: gravity turns it about
  // +y with 2 * 9.81 * 0.5 N m, so the hold torque is -9.81 N m. KDL and gravcomp both say that.
  const std::string xml =
      "<robot name=\"pendulum\"><link name=\"base\"/>"
      "<joint name=\"pivot\" type=\"continuous\"><parent link=\"base\"/><child link=\"bob\"/><axis xyz=\"0 1 0\"/></joint>"
      "<link name=\"bob\"><inertial><origin xyz=\"0.5 0 0\"/><mass value=\"2\"/>"
      "<inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link>"
      "<joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"carriage\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<link name=\"carriage\"><inertial><mass value=\"3\"/>"
      "<inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link></robot>";
  const Eigen::Vector3d g(0, 0, -9.81);
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromString(xml, tree));
  for (const std::string tip : {"bob", "carriage"}) {
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain("base", tip, chain));
    gravcomp::UrdfOptions options;
    options.tip = tip;
    const DynChain ours(gravcomp::specFromUrdfString(xml, options));
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
    const Eigen::VectorXd kdl = chainGravity(chain, q, g);
    // Revolute: hold -9.81 N m; prismatic lifting 3 kg along +z: hold +29.43 N.
    const double expected = tip == "bob" ? -9.81 : 3 * 9.81;
    EXPECT_NEAR(kdl[0], expected, 1e-12) << tip;
    EXPECT_NEAR(gravcompTorques(ours, q, g)[0], expected, 1e-12) << tip;
  }
}

TEST(KdlCrossCheck, RandomUrdfsMatchKdl) {
  const unsigned seed = baseSeed();
  constexpr int kRobots = 250, kPoses = 12;
  int with_branches = 0, loaded = 0, max_joints = 0;
  for (int r = 0; r < kRobots; ++r) {
    const unsigned robot_seed = seed + static_cast<unsigned>(r);
    SCOPED_TRACE("seed " + std::to_string(robot_seed) + " (robot " + std::to_string(r) +
                 " of base seed " + std::to_string(seed) + "; rerun with GRAVCOMP_KDL_SEED=" + std::to_string(robot_seed) + ")");
    Generator gen(robot_seed);
    const RandomRobot robot = gen.make();
    with_branches += robot.has_branches ? 1 : 0;
    const int n = static_cast<int>(robot.movable.size());
    max_joints = std::max(max_joints, n);

    gravcomp::UrdfOptions options;
    options.tip = robot.tip;
    gravcomp::ChainSpec spec_full, spec_bare;
    try {
      spec_full = gravcomp::specFromUrdfString(robot.with_branches, options, "random");
      spec_bare = gravcomp::specFromUrdfString(robot.without_branches, options, "random");
    } catch (const std::exception& e) {
      FAIL() << e.what() << "\n" << robot.with_branches;
    }
    const DynChain full(spec_full), bare(spec_bare);
    ASSERT_EQ(full.jointNames(), robot.movable);
    ASSERT_TRUE(spec_full.warnings.empty());
    // Without side branches the default tip is the same (a single line of fixed joints past the end).
    ASSERT_EQ(gravcomp::specFromUrdfString(robot.without_branches, {}, "random").joints.size(), robot.movable.size());

    KDL::Tree tree_full, tree_bare;
    ASSERT_TRUE(kdl_parser::treeFromString(robot.with_branches, tree_full)) << robot.with_branches;
    ASSERT_TRUE(kdl_parser::treeFromString(robot.without_branches, tree_bare));
    KDL::Chain chain_bare, chain_full;
    ASSERT_TRUE(tree_bare.getChain("base", robot.tip, chain_bare));
    ASSERT_TRUE(tree_full.getChain("base", robot.tip, chain_full));
    ASSERT_EQ(movableNames(chain_bare), robot.movable);

    for (int p = 0; p < kPoses; ++p) {
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i) {
        const auto [lo, hi] = robot.range.at(robot.movable[static_cast<std::size_t>(i)]);
        q[i] = std::uniform_real_distribution<double>(lo, hi)(gen.rng());
      }
      Eigen::Vector3d g;
      do g = Eigen::Vector3d(std::normal_distribution<double>()(gen.rng()), std::normal_distribution<double>()(gen.rng()),
                             std::normal_distribution<double>()(gen.rng()));
      while (g.norm() < 1e-3);
      g *= std::uniform_real_distribution<double>(0.1, 20.0)(gen.rng()) / g.norm();
      if (p == 0) g = Eigen::Vector3d(0, 0, -9.81);

      const Eigen::VectorXd ours_bare = gravcompTorques(bare, q, g);
      const Eigen::VectorXd ours_full = gravcompTorques(full, q, g);
      ASSERT_TRUE(agreeRelative(ours_bare, chainGravity(chain_bare, q, g))) << "ChainDynParam, pose " << p << "\n" << robot.without_branches;
      // getChain drops side branches: the chain of the full tree is the bare chain.
      ASSERT_TRUE(agreeRelative(ours_bare, chainGravity(chain_full, q, g))) << "ChainDynParam on the full tree's chain, pose " << p;
      ASSERT_TRUE(agreeRelative(ours_full, treeGravity(tree_full, robot.movable, q, g)))
          << "TreeIdSolver_RNE, pose " << p << "\n" << robot.with_branches;
      ASSERT_TRUE(agreeRelative(ours_bare, treeGravity(tree_bare, robot.movable, q, g))) << "TreeIdSolver_RNE (bare), pose " << p;
      loaded += ours_bare.cwiseAbs().maxCoeff() > 0.1 && ours_full.cwiseAbs().maxCoeff() > 0.1;
    }
  }
  // The comparisons were of real loads (above 0.1 N m or N on some joint), not of near-zero torques
  // that any two implementations share.
  EXPECT_GT(loaded, kRobots * kPoses * 9 / 10) << loaded << " of " << kRobots * kPoses;
  EXPECT_GT(with_branches, kRobots / 4);  // the generator exercised side branches
  EXPECT_GE(max_joints, 15);
}

}  // namespace
