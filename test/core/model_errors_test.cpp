// Building a Chain from a bad spec throws gravcomp::ModelError whose message names the joint, its
// link and the problem. The bad joint is the middle one of three, so a message naming joint 0 fails.

#include <functional>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::ChainSpec;
using gravcomp::Dynamic;
using gravcomp::ModelError;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ChainSpec goodSpec() {
  gravcomp_test::RandomChainGenerator random(5000);
  gravcomp_test::RandomChainOptions options;
  options.massless_fraction = 0.0;
  ChainSpec spec = random.chain(3, options);
  spec.joints[1].name = "elbow_joint";
  spec.joints[1].link_name = "forearm_link";
  return spec;
}

/// Builds the spec with `breakIt` applied to joint 1 and returns the ModelError's message.
std::string errorFor(const std::function<void(gravcomp::JointSpec&)>& breakIt) {
  ChainSpec spec = goodSpec();
  breakIt(spec.joints[1]);
  try {
    Chain<double, Dynamic> chain(spec);
  } catch (const ModelError& e) {
    EXPECT_THROW(gravcomp::validate(spec), ModelError);
    EXPECT_THROW((Chain<double, 3>(spec)), ModelError);
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something else than ModelError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no ModelError thrown";
  return {};
}

#define EXPECT_MESSAGE(message, ...)                                                           \
  do {                                                                                         \
    const std::string text = (message);                                                        \
    EXPECT_NE(text.find("elbow_joint"), std::string::npos) << text;                            \
    EXPECT_NE(text.find("forearm_link"), std::string::npos) << text;                           \
    for (const char* word : {__VA_ARGS__}) EXPECT_NE(text.find(word), std::string::npos) << "'" << word << "' in: " << text; \
  } while (0)

TEST(ModelErrors, GoodSpecBuilds) {
  EXPECT_NO_THROW(gravcomp::validate(goodSpec()));
  EXPECT_NO_THROW((Chain<double, Dynamic>{goodSpec()}));
  EXPECT_NO_THROW((Chain<double, 3>{goodSpec()}));
}

TEST(ModelErrors, EmptyChain) {
  try {
    Chain<double, Dynamic> chain{ChainSpec{}};
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no movable joints"), std::string::npos) << e.what();
  }
}

TEST(ModelErrors, NegativeMass) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.link.mass = -0.5; }), "mass", "negative");
}

TEST(ModelErrors, NaNMass) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.link.mass = kNaN; }), "mass", "finite");
}

TEST(ModelErrors, InfiniteMass) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.link.mass = std::numeric_limits<double>::infinity(); }), "mass");
}

TEST(ModelErrors, NaNInCom) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.link.com.y() = kNaN; }), "centre of mass");
}

TEST(ModelErrors, ZeroAxis) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.axis.setZero(); }), "axis", "zero");
}

TEST(ModelErrors, NaNAxis) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.axis.x() = kNaN; }), "axis");
}

TEST(ModelErrors, NonRotationPlacement) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.rotation = 1.01 * j.rotation; }), "rotation");
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.rotation(0, 1) += 1e-6; }), "rotation");
  // A reflection is orthogonal but not a rotation.
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.rotation = Eigen::Vector3d(1, 1, -1).asDiagonal(); }),
                 "rotation");
}

TEST(ModelErrors, NaNPlacement) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.position.z() = kNaN; }), "placement");
}

TEST(ModelErrors, NonSymmetricInertia) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.link.inertia(0, 1) += 1e-3; }), "inertia", "symmetric");
}

TEST(ModelErrors, NegativePrincipalMoment) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.link.inertia = Eigen::Vector3d(0.01, 0.01, -0.001).asDiagonal(); }),
                 "inertia", "negative principal moment");
}

TEST(ModelErrors, TriangleInequalityViolated) {
  // Principal moments 1, 1, 3 (turned off the axes): 1 + 1 < 3, no real body has them.
  gravcomp_test::RandomChainGenerator random(5100);
  const Eigen::Matrix3d r = random.rotation();
  const Eigen::Matrix3d bad = r * Eigen::Vector3d(1e-3, 1e-3, 3e-3).asDiagonal() * r.transpose();
  EXPECT_MESSAGE(errorFor([&](gravcomp::JointSpec& j) { j.link.inertia = 0.5 * (bad + bad.transpose()); }), "inertia",
                 "triangle");
}

TEST(ModelErrors, LowerAboveUpper) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) {
                   j.lower = 0.5;
                   j.upper = -0.5;
                 }),
                 "lower", "upper");
}

TEST(ModelErrors, NaNLimit) {
  EXPECT_MESSAGE(errorFor([](gravcomp::JointSpec& j) { j.upper = kNaN; }), "limit");
}

TEST(ModelErrors, NaNToolPoint) {
  ChainSpec spec = goodSpec();
  spec.tool_point.x() = kNaN;
  EXPECT_THROW((Chain<double, Dynamic>{spec}), ModelError);
}

TEST(ModelErrors, UnnamedJointStillNamesItsLink) {
  ChainSpec spec = goodSpec();
  spec.joints[2].name.clear();
  spec.joints[2].link.mass = -1;
  try {
    Chain<double, Dynamic> chain(spec);
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("link2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("negative"), std::string::npos) << e.what();
  }
}

TEST(ModelErrors, FixedSizeMismatchNamesBothCounts) {
  gravcomp_test::RandomChainGenerator random(5200);
  const ChainSpec spec = random.chain(4);
  try {
    Chain<double, 3> chain(spec);
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    // Word for word the message chain.hpp quotes for checkJointCount().
    EXPECT_STREQ(e.what(), "the chain has 4 movable joints but the model is fixed at N = 3");
  }
  EXPECT_THROW((Chain<double, 7>(spec)), ModelError);
  EXPECT_THROW((Chain<float, 3>(spec)), ModelError);
  EXPECT_NO_THROW((Chain<double, 4>(spec)));
}

TEST(ModelErrors, InertiaProblemHelper) {
  EXPECT_EQ(gravcomp::inertiaProblem(Eigen::Matrix3d::Zero()), "");
  EXPECT_EQ(gravcomp::inertiaProblem(Eigen::Vector3d(1, 1, 2).asDiagonal()), "");  // a thin disc: on the bound
  EXPECT_NE(gravcomp::inertiaProblem(Eigen::Vector3d(1, 1, 2.1).asDiagonal()), "");
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(2, 2) = kNaN;
  EXPECT_NE(gravcomp::inertiaProblem(nan), "");
}

}  // namespace
