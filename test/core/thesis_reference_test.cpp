// The library's O(N) backward recursion against a plain transcription of the thesis's O(N^2) method
// (thesis §2.1; reference_model.hpp): for each joint, every distal COM transformed into its frame,
// sum m_j C_j, crossed with the gravity in that frame, component along the axis, negated.
// The reference runs in long double, so what is left is the library's double rounding: agree to
// 1e-12 relative (docs/design.md §2's comparison), max_i |tau_i - ref_i| <= 1e-12 max(1, max_i |ref_i|).

#include <cstdint>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp_test::RandomChainGenerator;

void compareWithThesis(int n, std::uint64_t seed, const gravcomp_test::RandomChainOptions& options) {
  SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << n);
  RandomChainGenerator random(seed);
  const gravcomp::ChainSpec spec = random.chain(n, options);
  const Chain<double, Dynamic> chain(spec);
  gravcomp::Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd tau(n);
  for (int pose = 0; pose < 4; ++pose) {
    const Eigen::VectorXd q = random.jointPositions(spec);
    const Eigen::Vector3d g = random.gravity();
    ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, tau), gravcomp::Status::Ok);
    const gravcomp_test::VecX<long double> reference =
        gravcomp_test::seedCompensation<long double>(spec, q.cast<long double>(), g.cast<long double>());
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, reference, 1e-12)) << "pose " << pose;
  }
}

TEST(ThesisReference, RandomChainsUpTo50Links) {
  std::uint64_t seed = 20130601;
  for (int n : {1, 2, 3, 4, 5, 6, 7, 8, 10, 13, 20, 31, 50})
    for (int trial = 0; trial < 20; ++trial) compareWithThesis(n, seed++, {});
}

TEST(ThesisReference, AllRevolute) {
  gravcomp_test::RandomChainOptions options;
  options.prismatic_fraction = 0.0;
  std::uint64_t seed = 77;
  for (int n : {1, 3, 7, 25}) compareWithThesis(n, seed++, options);
}

TEST(ThesisReference, AllPrismatic) {
  gravcomp_test::RandomChainOptions options;
  options.prismatic_fraction = 1.0;
  std::uint64_t seed = 88;
  for (int n : {1, 3, 7, 25}) compareWithThesis(n, seed++, options);
}

// Only coordinate axes (+-x, +-y, +-z): the exact special cases of the axis-to-z rotation.
TEST(ThesisReference, CoordinateAxesOnly) {
  gravcomp_test::RandomChainOptions options;
  options.coordinate_axis_fraction = 1.0;
  std::uint64_t seed = 99;
  for (int n : {2, 6, 12, 40}) compareWithThesis(n, seed++, options);
}

// Mostly massless links (80 %): the distal sums are carried through many zero-mass links.
TEST(ThesisReference, MostlyMassless) {
  gravcomp_test::RandomChainOptions options;
  options.massless_fraction = 0.8;
  std::uint64_t seed = 111;
  for (int n : {2, 5, 9, 30}) compareWithThesis(n, seed++, options);
}

}  // namespace
