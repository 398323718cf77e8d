// The per-tick path never touches the heap. This executable links the counting allocators
// (allocation_counter.hpp: operator new and delete in every form and, on glibc, the malloc
// family). The counters count only while `armed`; nothing inside an armed region calls
// GoogleTest (whose assertions allocate). The test first proves that each counter sees an
// allocation, so it cannot pass vacuously.

#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "gravcomp/batch.hpp"
#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"

// ------------------------------------------------------------------------------------------------

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;

using Counts = gravcomp::testing::AllocationCounts;
using Armed = gravcomp::testing::AllocationWatch;

// Kept outside the armed regions' scopes so the compiler cannot drop the allocations.
std::vector<int>* g_vector_sink = nullptr;
Eigen::VectorXd g_eigen_sink;

TEST(NoAllocation, CountersSeeAllocations) {
  Armed armed;
  g_vector_sink = new std::vector<int>(100);
  Counts counts = armed.stop();
  EXPECT_GE(counts.news, 2) << "operator new not counted";  // the vector object and its buffer
  Armed armed_delete;
  delete g_vector_sink;
  g_vector_sink = nullptr;
  counts = armed_delete.stop();
  EXPECT_GE(counts.deletes, 2) << "operator delete not counted";

#if GRAVCOMP_TEST_COUNTS_MALLOC
  Armed armed_eigen;
  g_eigen_sink.resize(1000);  // Eigen allocates with std::malloc, not operator new
  counts = armed_eigen.stop();
  EXPECT_GE(counts.mallocs, 1) << "malloc not counted";
  Armed armed_free;
  g_eigen_sink.resize(0);
  counts = armed_free.stop();
  EXPECT_GE(counts.frees, 1) << "free not counted";
#endif
}

void expectNone(const Counts& counts, const char* what) {
  EXPECT_EQ(counts.news, 0) << what << ": operator new called " << counts.news << " times";
  EXPECT_EQ(counts.deletes, 0) << what << ": operator delete called " << counts.deletes << " times";
  EXPECT_EQ(counts.mallocs, 0) << what << ": malloc called " << counts.mallocs << " times";
  EXPECT_EQ(counts.frees, 0) << what << ": free called " << counts.frees << " times";
}

// Everything a controller calls per tick, many times, for one Chain<Scalar, N>.
template <typename Scalar, int N>
void perTickPathIsAllocationFree(int n, std::uint64_t seed, const char* what) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  using Vec = gravcomp::JointVector<Scalar, N>;
  using Vec3 = gravcomp::Vector3<Scalar>;
  using Isometry = typename Chain<Scalar, N>::Isometry;
  gravcomp_test::RandomChainGenerator random(seed);
  gravcomp::ChainSpec spec = random.chain(n);
  // Folded joints (the other arm, a gripper finger and its mimic), with names too long for the
  // small-string buffer: looking them up by name must not build a std::string.
  gravcomp::FoldedJointSpec folded;
  folded.name = "other_arm_shoulder_joint";
  folded.chain_link = n - 1;
  folded.position = Eigen::Vector3d(0.1, 0.2, 0.0);
  folded.link.mass = 1.5;
  folded.link.com = Eigen::Vector3d(0.2, 0.0, 0.0);
  folded.link.inertia = Eigen::Matrix3d::Identity() * 0.01;
  spec.folded.push_back(folded);
  folded.name = "other_arm_finger_joint_left";
  folded.type = gravcomp::JointType::Prismatic;
  folded.parent = 0;
  spec.folded.push_back(folded);
  folded.name = "other_arm_finger_joint_right";
  folded.mimic_of = 1;
  folded.multiplier = -1.0;
  spec.folded.push_back(folded);

  // Set-up: may allocate.
  Chain<Scalar, N> chain(spec);
  Workspace<Scalar, N> ws(chain);
  Vec q = random.jointPositions(spec).cast<Scalar>();
  Vec tau = Vec::Zero(n), tau_poses = Vec::Zero(n), tau_motor = Vec::Zero(n);
  typename Chain<Scalar, N>::Jacobian jacobian = Chain<Scalar, N>::Jacobian::Zero(6, n);
  gravcomp::detail::PerJoint<Isometry, N> poses{};
  gravcomp::detail::sizePerJoint<Isometry, N>(poses, n);
  using TransmissionMatrix = typename gravcomp::LinearTransmission<Scalar, N>::Matrix;
  TransmissionMatrix t = TransmissionMatrix::Identity(n, n) * Scalar(10);
  for (int r = 1; r < n; ++r) t(r, r - 1) = Scalar(0.5);
  const gravcomp::LinearTransmission<Scalar, N> transmission(t);
  const Vec3 reading(Scalar(0.3), Scalar(-0.2), Scalar(9.7));
  const Vec3 payload_com(Scalar(0.01), Scalar(0.02), Scalar(0.03));
  Vec q_bad = q;
  q_bad[0] = std::numeric_limits<Scalar>::quiet_NaN();
  int failures = 0, expected_failures = 0;
  Scalar checksum = 0;

  Armed armed;
  for (int tick = 0; tick < 500; ++tick) {
    q[tick % n] += Scalar(1e-3);
    const Vec3 g = gravcomp::apparentGravity(reading, gravcomp::rotationFromRpy(Scalar(1e-3) * Scalar(tick), Scalar(0.1), Scalar(0)));
    failures += gravcomp::compensation(chain, ws, q, g, tau) != Status::Ok;
    failures += gravcomp::forwardKinematics(chain, ws, q) != Status::Ok;
    failures += gravcomp::linkPoses(chain, ws, poses) != Status::Ok;
    failures += gravcomp::compensationFromPoses(chain, poses, g, tau_poses) != Status::Ok;
    checksum += gravcomp::toolPosition(chain, ws).sum() + gravcomp::linkPose(chain, ws, n - 1).translation().x();
    failures += gravcomp::toolJacobian(chain, ws, jacobian) != Status::Ok;
    failures += transmission.motorTorques(tau, tau_motor) != Status::Ok;
    failures += chain.setPayload(n - 1, Scalar(0.1) * Scalar(tick % 7), payload_com) != Status::Ok;
    failures += chain.setFoldedJoint("other_arm_shoulder_joint", Scalar(1e-3) * Scalar(tick)) != Status::Ok;
    failures += chain.setFoldedJoint(1, Scalar(1e-4) * Scalar(tick % 40)) != Status::Ok;
    if (tick % 50 == 0) {
      expected_failures += 3;
      failures += chain.setFoldedJoint("no_such_folded_joint_name", Scalar(0)) != Status::Ok;
      failures += chain.setFoldedJoint(2, Scalar(0)) != Status::Ok;  // a mimic: its master sets it
      failures += chain.setFoldedJoint(0, std::numeric_limits<Scalar>::quiet_NaN()) != Status::Ok;
      failures += chain.clearPayload(0) != Status::Ok;
      expected_failures += 3;  // the error paths must not allocate either
      failures += gravcomp::compensation(chain, ws, q_bad, g, tau) != Status::Ok;
      failures += chain.setPayload(n, Scalar(1), payload_com) != Status::Ok;
      failures += chain.setPayload(0, Scalar(-1), payload_com) != Status::Ok;
    }
    checksum += tau.sum() + tau_poses.sum() + tau_motor.sum() + jacobian.sum();
  }
  const Counts counts = armed.stop();
  expectNone(counts, what);
  EXPECT_EQ(failures, expected_failures) << what;
  EXPECT_TRUE(std::isfinite(static_cast<double>(checksum))) << what;
}

TEST(NoAllocation, FixedThreeDouble) { perTickPathIsAllocationFree<double, 3>(3, 9000, "Chain<double, 3>"); }
TEST(NoAllocation, FixedSevenDouble) { perTickPathIsAllocationFree<double, 7>(7, 9001, "Chain<double, 7>"); }
TEST(NoAllocation, DynamicDouble) { perTickPathIsAllocationFree<double, Dynamic>(9, 9002, "Chain<double, Dynamic>"); }
TEST(NoAllocation, DynamicDoubleLong) { perTickPathIsAllocationFree<double, Dynamic>(40, 9003, "Chain<double, Dynamic> N=40"); }
TEST(NoAllocation, FixedThreeFloat) { perTickPathIsAllocationFree<float, 3>(3, 9004, "Chain<float, 3>"); }

// The fixed-N convenience overload builds its workspace on the stack.
TEST(NoAllocation, FixedConvenienceOverload) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  const Chain<double, 7> chain(gravcomp_test::RandomChainGenerator(9005).chain(7));
  gravcomp::JointVector<double, 7> q = gravcomp::JointVector<double, 7>::Constant(0.2), tau;
  double checksum = 0;
  Armed armed;
  for (int tick = 0; tick < 200; ++tick) {
    q[tick % 7] += 1e-3;
    tau = gravcomp::compensation(chain, q, gravcomp::levelGravity());
    checksum += tau.sum();
  }
  expectNone(armed.stop(), "compensation(chain, q, g)");
  EXPECT_TRUE(std::isfinite(checksum));
}

}  // namespace

namespace {
// compensationBatch and regressorBatch on every path this CPU has, double and float: the
// workspace is the only allocation.
template <typename Scalar>
void batchAllocatesNothing() {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  gravcomp_test::RandomChainGenerator random(31);
  const gravcomp::Chain<Scalar, gravcomp::Dynamic> chain(random.chain(6));
  gravcomp::BatchWorkspace<Scalar> ws(chain);
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Mat q = Mat::Constant(6, 37, Scalar(0.3));
  const Eigen::Matrix<Scalar, 3, Eigen::Dynamic> g = Eigen::Matrix<Scalar, 3, 1>(0, 0, Scalar(-9.81)).replicate(1, 37);
  Mat tau(6, 37), y(6, 24 * 37);
  int failures = 0;
  for (gravcomp::BatchPath path : {gravcomp::BatchPath::Auto, gravcomp::BatchPath::Portable, gravcomp::BatchPath::Sse2, gravcomp::BatchPath::Avx2,
                                   gravcomp::BatchPath::Avx512}) {
    if (!gravcomp::batchPathAvailable(path)) continue;
    Armed armed;
    for (int k = 0; k < 20; ++k) {
      failures += gravcomp::compensationBatch(chain, ws, q, g, tau, path) != Status::Ok;
      failures += gravcomp::regressorBatch(chain, ws, q, g, y, path) != Status::Ok;
    }
    const Counts counts = armed.stop();
    expectNone(counts, gravcomp::batchPathName(path));
  }
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(tau.allFinite());
  EXPECT_TRUE(y.allFinite());
}

TEST(NoAllocation, BatchDouble) { batchAllocatesNothing<double>(); }
TEST(NoAllocation, BatchFloat) { batchAllocatesNothing<float>(); }
}  // namespace
