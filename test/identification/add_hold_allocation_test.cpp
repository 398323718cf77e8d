// MassIdentifier::addHold and addHoldWithRegressor allocate nothing after construction, fixed N
// and Dynamic, with and without offsets.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "random_chain.hpp"

namespace {

template <int N>
void addHoldsWatched(const gravcomp::Chain<double, N>& chain, bool offsets) {
  gravcomp::identification::Settings settings;
  settings.offsets = offsets;
  gravcomp::identification::MassIdentifier<N> identifier(chain, settings);
  const int n = chain.size();
  gravcomp::JointVector<double, N> q = gravcomp::JointVector<double, N>::Constant(n, 0.3);
  gravcomp::JointVector<double, N> tau = gravcomp::JointVector<double, N>::Constant(n, 0.1);
  Eigen::Vector3d g(0.5, -0.2, -9.7);
  gravcomp::Workspace<double, N> ws(chain);
  Eigen::MatrixXd y(n, gravcomp::kParametersPerLink * n);
  EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, q, g, y), gravcomp::Status::Ok);
  int ok = 0;
  gravcomp::testing::AllocationWatch watch;
  for (int k = 0; k < 50; ++k) {
    q[k % n] += 0.1;
    g.x() = -g.x();
    ok += identifier.addHold(q, g, tau) == gravcomp::Status::Ok;
    ok += identifier.addHoldWithRegressor(y, g, tau) == gravcomp::Status::Ok;
  }
  const gravcomp::testing::AllocationCounts counts = watch.stop();
  EXPECT_EQ(ok, 100);
  EXPECT_EQ(counts.total(), 0);
}

TEST(IdentificationAllocation, TheCounterSeesAllocations) { EXPECT_TRUE(gravcomp::testing::countsAllocations()); }

TEST(IdentificationAllocation, AddHoldAllocatesNothing) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  const gravcomp::Chain<double, 3> raven(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  const gravcomp::Chain<double, gravcomp::Dynamic> raven_dynamic(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  gravcomp_test::RandomChainGenerator random(5);
  const gravcomp::Chain<double, 7> seven(random.chain(7));
  const gravcomp::Chain<double, gravcomp::Dynamic> twelve(random.chain(12));
  for (bool offsets : {false, true}) {
    SCOPED_TRACE(offsets ? "offsets" : "no offsets");
    addHoldsWatched<3>(raven, offsets);
    addHoldsWatched<gravcomp::Dynamic>(raven_dynamic, offsets);
    addHoldsWatched<7>(seven, offsets);
    addHoldsWatched<gravcomp::Dynamic>(twelve, offsets);
  }
}

}  // namespace
