// gravityRegressor(): Y(q, g) times the chain's mass parameters is the compensation, on random
// chains with payloads, on the RAVEN arms (with the parameters of the thesis's Table 2.3), at fixed and Dynamic N; Y is linear in g; rows are zero
// before their joint; bad inputs zero Y with a status.

#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;
using gravcomp_test::RandomChainGenerator;

template <int N>
void regressorReproducesCompensation(std::uint64_t first_seed, int n) {
  for (std::uint64_t seed = first_seed; seed < first_seed + 10; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << n);
    RandomChainGenerator random(seed);
    Chain<double, N> chain(random.chain(n));
    const int link = random.integer(0, n - 1);
    ASSERT_EQ(chain.setPayload(link, random.uniform(0.05, 2.0), random.vector(0.3)), Status::Ok);
    Workspace<double, N> ws(chain);
    gravcomp::RegressorMatrix<double, N> y(n, gravcomp::kParametersPerLink * n);
    const gravcomp::ParameterVector<double, N> theta = gravcomp::massParameters(chain);
    for (int pose = 0; pose < 4; ++pose) {
      const gravcomp::JointVector<double, N> q = Eigen::VectorXd::NullaryExpr(n, [&](Eigen::Index) { return random.uniform(-3, 3); });
      const Eigen::Vector3d g = random.direction() * random.uniform(1.0, 15.0);
      ASSERT_EQ(gravcomp::gravityRegressor(chain, ws, q, g, y), Status::Ok);
      gravcomp::JointVector<double, N> tau(n);
      ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, tau), Status::Ok);
      EXPECT_TRUE(gravcomp_test::torquesAgree(Eigen::VectorXd(y * theta), tau, 1e-12));
      for (int i = 1; i < n; ++i)
        EXPECT_EQ(y.row(i).head(gravcomp::kParametersPerLink * i).cwiseAbs().maxCoeff(), 0.0) << "row " << i;
      // Linear in g: Y(q, g) = sum_a g_a Y(q, e_a).
      gravcomp::RegressorMatrix<double, N> sum = gravcomp::RegressorMatrix<double, N>::Zero(n, gravcomp::kParametersPerLink * n);
      gravcomp::RegressorMatrix<double, N> unit(n, gravcomp::kParametersPerLink * n);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(gravcomp::gravityRegressor(chain, ws, q, Eigen::Vector3d::Unit(a), unit), Status::Ok);
        sum += g[a] * unit;
      }
      EXPECT_TRUE(gravcomp_test::matricesAgree(sum, y, 1e-12));
    }
  }
}

TEST(Regressor, ReproducesCompensationFixedThree) { regressorReproducesCompensation<3>(100, 3); }
TEST(Regressor, ReproducesCompensationFixedSeven) { regressorReproducesCompensation<7>(200, 7); }
TEST(Regressor, ReproducesCompensationDynamic) {
  for (int n : {1, 2, 5, 12}) regressorReproducesCompensation<Dynamic>(300 + 17 * static_cast<std::uint64_t>(n), n);
}

// The thesis's Table 2.3, typed from the thesis: link masses (g) and centres of mass in each
// link's own DH frame (m), left (gold) and right (green) arm, as printed.
struct ThesisRow {
  double grams;
  Eigen::Vector3d left, right;
};
const ThesisRow kTable23[3] = {{494, {0.007, 0.097, -0.138}, {-0.007, -0.097, 0.138}},
                               {750, {-0.002, -0.183, -0.231}, {0.002, -0.183, 0.231}},
                               {231, {0, 0, 0}, {0, 0, 0}}};

// theta = (m_j, m_j c_j) per link, from the table; `mirrored` takes the right arm's link-2 x as
// -0.002 m instead of the printed +0.002, as raven.hpp's ComSource::Thesis documents.
gravcomp::ParameterVector<double, 3> thesisParameters(gravcomp::raven::Arm arm, bool mirrored) {
  gravcomp::ParameterVector<double, 3> theta;
  for (int j = 0; j < 3; ++j) {
    const ThesisRow& row = kTable23[j];
    Eigen::Vector3d com = arm == gravcomp::raven::Arm::Left ? row.left : row.right;
    if (mirrored && arm == gravcomp::raven::Arm::Right && j == 1) com.x() = -0.002;
    theta[4 * j] = row.grams / 1000.0;
    theta.segment<3>(4 * j + 1) = row.grams / 1000.0 * com;
  }
  return theta;
}

TEST(Regressor, RavenArmsInTheirOwnFrames) {
  using gravcomp::raven::Arm;
  using gravcomp::raven::ComSource;
  for (const auto& [arm, source, mirrored] : {std::tuple{Arm::Left, ComSource::Thesis, false}, std::tuple{Arm::Right, ComSource::Thesis, true},
                                             std::tuple{Arm::Right, ComSource::ThesisLiteral, false}}) {
    SCOPED_TRACE(::testing::Message() << (arm == Arm::Left ? "left" : "right") << (mirrored ? ", mirrored" : ""));
    const Chain<double, 3> chain(gravcomp::raven::spec(arm, source));
    Workspace<double, 3> ws(chain);
    gravcomp::RegressorMatrix<double, 3> y;
    const Eigen::Vector3d q = gravcomp::raven::home();
    const Eigen::Vector3d g(1.2, -0.7, -9.6);
    ASSERT_EQ(gravcomp::gravityRegressor(chain, ws, q, g, y), Status::Ok);
    // The parameters are in each link's own frame, as the table gives them.
    const gravcomp::ParameterVector<double, 3> theta = thesisParameters(arm, mirrored);
    EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::massParameters(chain), theta, 1e-15));
    EXPECT_TRUE(gravcomp_test::torquesAgree(Eigen::VectorXd(y * theta), gravcomp::compensation(chain, q, g), 1e-13));
  }
}

TEST(Regressor, BadInputsZeroTheMatrix) {
  RandomChainGenerator random(7);
  const Chain<double, Dynamic> chain(random.chain(4));
  Workspace<double, Dynamic> ws(chain);
  Eigen::MatrixXd y = Eigen::MatrixXd::Ones(4, 16);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, q, Eigen::Vector3d(0, std::nan(""), -9.81), y), Status::NonFiniteInput);
  EXPECT_EQ(y.cwiseAbs().maxCoeff(), 0.0);
  y.setOnes();
  Eigen::VectorXd bad_q = q;
  bad_q[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, bad_q, Eigen::Vector3d(0, 0, -9.81), y), Status::NonFiniteInput);
  EXPECT_EQ(y.cwiseAbs().maxCoeff(), 0.0);
  Eigen::MatrixXd wrong = Eigen::MatrixXd::Ones(4, 15);
  EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, q, Eigen::Vector3d(0, 0, -9.81), wrong), Status::SizeMismatch);
  EXPECT_EQ(wrong(0, 0), 1.0);  // a wrong-size output is left alone
  y.setOnes();
  EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, Eigen::VectorXd::Zero(3), Eigen::Vector3d(0, 0, -9.81), y), Status::SizeMismatch);
  EXPECT_EQ(y.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
