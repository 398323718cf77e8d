// The per-tick path never touches the heap. This executable replaces the global operator new and
// delete (every sized / aligned / nothrow form) with counting versions and, on glibc, also
// interposes malloc / calloc / realloc / free / the aligned allocators, because Eigen's dynamic
// storage goes to std::malloc directly and would slip past operator new. The counters count only
// while `armed`; nothing inside an armed region calls GoogleTest (whose assertions allocate).
// The test first proves that each counter sees an allocation, so it cannot pass vacuously.

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"

// ------------------------------------------------------------------------------------------------
// Counting allocators.

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_new_calls{0};     // operator new / new[] (any form)
std::atomic<long> g_delete_calls{0};  // operator delete / delete[] (any form, non-null)
std::atomic<long> g_malloc_calls{0};  // malloc, calloc, realloc, aligned allocators
std::atomic<long> g_free_calls{0};    // free (non-null)

inline void countIf(std::atomic<long>& counter) {
  if (g_armed.load(std::memory_order_relaxed)) counter.fetch_add(1, std::memory_order_relaxed);
}

void* allocate(std::size_t size) {
  countIf(g_new_calls);
  return std::malloc(size ? size : 1);
}
void* allocateAligned(std::size_t size, std::align_val_t alignment) {
  countIf(g_new_calls);
  const std::size_t a = static_cast<std::size_t>(alignment) < sizeof(void*) ? sizeof(void*)
                                                                            : static_cast<std::size_t>(alignment);
  void* p = nullptr;
  if (posix_memalign(&p, a, size ? size : 1) != 0) return nullptr;
  return p;
}
void release(void* p) noexcept {
  if (!p) return;
  countIf(g_delete_calls);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* p = allocateAligned(size, alignment)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  if (void* p = allocateAligned(size, alignment)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAligned(size, alignment);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }

#if defined(__GLIBC__)
#define GRAVCOMP_TEST_COUNTS_MALLOC 1
// glibc lets a program supply its own malloc family; these forward to glibc's allocator.
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;

void* malloc(std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  if (p) countIf(g_free_calls);
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#else
#define GRAVCOMP_TEST_COUNTS_MALLOC 0
#endif

// ------------------------------------------------------------------------------------------------

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;

struct Counts {
  long news = 0, deletes = 0, mallocs = 0, frees = 0;
};

class Armed {
 public:
  Armed() {
    g_new_calls = g_delete_calls = g_malloc_calls = g_free_calls = 0;
    g_armed.store(true);
  }
  Counts stop() {
    g_armed.store(false);
    return Counts{g_new_calls.load(), g_delete_calls.load(), g_malloc_calls.load(), g_free_calls.load()};
  }
  ~Armed() { g_armed.store(false); }
};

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
