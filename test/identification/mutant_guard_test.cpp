// Closed forms for what scripts/mutants.sh found no identification test looking at: each test here
// kills a mutant of scripts/mutants.txt that survived the rest of the suite (named in the comment).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"

namespace {
using gravcomp::Status;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;
using gravcomp::identification::MassIdentifier;
using gravcomp::identification::Result;

constexpr double kG = 9.81;

// Mutant ident-sigma-unscaled. One vertical slider carrying m: with the base tilted by t_h, hold h
// needs tau_h = x_h m, x_h = g cos t_h. Given torques with known errors, the least-squares mass
// through the origin and its standard deviation are m = sum x tau / sum x^2 and
// sigma = s / sqrt(sum x^2), s^2 = RSS / (holds - 1): the library must report sigma in kg.
TEST(MutantGuard, AMassesStandardDeviationIsTheLeastSquaresOneInKilograms) {
  gravcomp::ChainSpec spec;
  gravcomp::JointSpec slider;
  slider.name = "slide";
  slider.link_name = "carriage";
  slider.type = gravcomp::JointType::Prismatic;
  slider.link.mass = 1.0;  // nominal: the holds say 1.5 kg
  spec.joints.push_back(slider);
  spec.tool_point = Eigen::Vector3d(0, 0, 0.5);  // a length scale of 0.5 m, so kg and kg m differ
  const DynChain chain(spec);

  const std::vector<double> tilts = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
  const std::vector<double> errors = {0.010, -0.020, 0.015, 0.005, -0.012, 0.003};  // N
  MassIdentifier<gravcomp::Dynamic> identifier(chain);
  double sxx = 0.0, sxt = 0.0;
  std::vector<double> x, tau;
  for (std::size_t h = 0; h < tilts.size(); ++h) {
    x.push_back(kG * std::cos(tilts[h]));
    tau.push_back(x.back() * 1.5 + errors[h]);
    sxx += x.back() * x.back();
    sxt += x.back() * tau.back();
    const Eigen::Vector3d g_B(kG * std::sin(tilts[h]), 0.0, -kG * std::cos(tilts[h]));
    ASSERT_EQ(identifier.addHold(Eigen::VectorXd::Zero(1), g_B, Eigen::VectorXd::Constant(1, tau.back())), Status::Ok);
  }
  const double mass = sxt / sxx;
  double rss = 0.0;
  for (std::size_t h = 0; h < x.size(); ++h) rss += (tau[h] - x[h] * mass) * (tau[h] - x[h] * mass);
  const double s = std::sqrt(rss / static_cast<double>(x.size() - 1));

  const Result result = identifier.solve();
  ASSERT_EQ(result.rank, 1);  // only the mass loads a slider
  ASSERT_FALSE(result.parameters.empty());
  const auto& m = result.parameters.front();
  ASSERT_EQ(m.name, "carriage.m");
  EXPECT_NEAR(m.value, mass, 1e-12);
  EXPECT_NEAR(result.sigma_residual, s, 1e-12);
  EXPECT_NEAR(m.sigma, s / std::sqrt(sxx), 1e-12) << "kg, not length-scaled";
}

// One link turning about z under gravity along -y, link frame = joint frame, its first moment
// (mc_x, mc_y); a folded body hangs from it: a joint at (a, 0, 0) turning about z, the body's
// centre of mass b from it. At joint q and folded position phi the hold torque is
//   tau = g (cos q (mc_x + M (a + b cos phi)) - sin q (mc_y + M b sin phi)).
struct FoldedArm {
  double mcx = 0.6, mcy = -0.15;             // the truth, kg m
  double body_mass = 0.8, a = 0.4, b = 0.25;  // kg, m, m
  DynChain chain(double nominal_mcx, double nominal_mcy) const {
    gravcomp::ChainSpec spec;
    gravcomp::JointSpec joint;
    joint.name = "shoulder";
    joint.link_name = "arm";
    joint.link.mass = 2.0;
    joint.link.com = Eigen::Vector3d(nominal_mcx, nominal_mcy, 0.0) / joint.link.mass;
    joint.link.inertia = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
    spec.joints.push_back(joint);
    gravcomp::FoldedJointSpec folded;
    folded.name = "wrist";
    folded.link_name = "hand";
    folded.chain_link = 0;
    folded.position = Eigen::Vector3d(a, 0.0, 0.0);
    folded.link.mass = body_mass;
    folded.link.com = Eigen::Vector3d(b, 0.0, 0.0);
    folded.link.inertia = Eigen::Vector3d(0.001, 0.001, 0.001).asDiagonal();
    spec.folded.push_back(folded);
    return DynChain(spec);
  }
  double torque(double q, double phi) const {
    return kG * (std::cos(q) * (mcx + body_mass * (a + b * std::cos(phi))) - std::sin(q) * (mcy + body_mass * b * std::sin(phi)));
  }
};

// Mutant ident-folded-load-sign. The folded body is known: its load comes off the measured torque,
// and what is left identifies the link's own first moment exactly, wherever the body was.
TEST(MutantGuard, AFoldedBodysKnownLoadComesOffTheMeasuredTorque) {
  const FoldedArm truth;
  DynChain chain = truth.chain(0.3, 0.1);  // a wrong nominal: the holds must move it
  // The closed form agrees with the library's compensation on the true arm (the torque's sign).
  DynChain true_arm = truth.chain(truth.mcx, truth.mcy);
  ASSERT_EQ(true_arm.setFoldedJoint("wrist", 0.9), Status::Ok);
  const Eigen::Vector3d g_B(0.0, -kG, 0.0);
  ASSERT_NEAR(gravcomp::compensation(true_arm, Eigen::VectorXd::Constant(1, 0.6), g_B)[0], truth.torque(0.6, 0.9), 1e-12);

  MassIdentifier<gravcomp::Dynamic> identifier(chain);
  for (double q : {-1.0, 0.0, 0.6, 1.3})
    for (double phi : {0.0, 0.9, 2.0, -1.4}) {
      ASSERT_EQ(chain.setFoldedJoint("wrist", phi), Status::Ok);
      ASSERT_EQ(identifier.addHold(Eigen::VectorXd::Constant(1, q), g_B, Eigen::VectorXd::Constant(1, truth.torque(q, phi))), Status::Ok);
    }
  const Result result = identifier.solve();
  EXPECT_EQ(result.rank, 2);  // mc_x and mc_y; the mass and mc_z have no lever about z
  EXPECT_NEAR(result.theta[1], truth.mcx, 1e-10);
  EXPECT_NEAR(result.theta[2], truth.mcy, 1e-10);
  EXPECT_LT(result.residual_rms, 1e-10);
}

}  // namespace
