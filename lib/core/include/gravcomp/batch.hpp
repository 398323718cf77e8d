#pragma once
// compensationBatch: G(q, g_B) for K configurations at once, vectorised across configurations
// (one SIMD lane per configuration: SSE2 on every x86-64, AVX2+FMA and AVX-512 where the CPU has
// them, chosen at run time; a portable path elsewhere). For sweeps, identification and sizing,
// where thousands of configurations share one chain. Each configuration's result is the single
// call's to rounding (the same recursion and the same polynomial sines, in another order of
// operations where FMA is used).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp {

/// Which kernel runs a batch. Auto: the widest this CPU has.
enum class BatchPath { Auto, Portable, Sse2, Avx2, Avx512 };
/// True when this CPU (and this build) can run `path`.
bool batchPathAvailable(BatchPath path) noexcept;
/// What Auto resolves to here.
BatchPath bestBatchPath() noexcept;
const char* batchPathName(BatchPath path) noexcept;

/// The batch's scratch memory, sized for a chain: the packed chain and one block of lanes.
/// Building it allocates; compensationBatch then never does.
template <typename Scalar>
class BatchWorkspace {
 public:
  template <int N>
  explicit BatchWorkspace(const Chain<Scalar, N>& chain) : joints_(chain.size()) {
    packed_.resize(static_cast<std::size_t>(joints_) * kPackedPerJoint);
    // The kernel's vectors: q or cos, sin and gravity per joint (5 per joint), 64-byte aligned.
    block_.resize(static_cast<std::size_t>(5 * joints_ + 1) * kMaxLanes + kMaxLanes);
  }
  int joints() const noexcept { return joints_; }

  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using ConstMatrixRef = Eigen::Ref<const Matrix>;
  using MatrixRef = Eigen::Ref<Matrix>;
  using ConstGravityRef = Eigen::Ref<const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>>;

  /// Per joint: fixed rotation (9, column-major), fixed position (3), first moment (3), mass,
  /// 1 for revolute or 0 for prismatic.
  static constexpr int kPackedPerJoint = 17;
  static constexpr int kMaxLanes = 64 / static_cast<int>(sizeof(Scalar));  // one AVX-512 register
  std::vector<Scalar> packed_, block_;

 private:
  int joints_;
};

/// TAU.col(k) = G(Q.col(k), G.col(k)) for every k: Q is n x K (rad, m), G 3 x K (m/s^2, apparent
/// gravity in B), TAU n x K. noexcept and allocation-free. A size mismatch leaves TAU zeroed (when
/// it has the right size) and says so, as do matrices whose columns are not contiguous; a path this
/// CPU cannot run gives BadValue; a configuration with a non-finite input or result gets a zero
/// column and NonFiniteInput (or NonFiniteResult) while the others are computed.
template <typename Scalar, int N>
Status compensationBatch(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws,
                         const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                         const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity,
                         typename BatchWorkspace<Scalar>::MatrixRef tau,
                         BatchPath path = BatchPath::Auto) noexcept;

namespace detail {
// The kernels, one per instruction set (src/batch_*.cpp): `count` configurations, columns of
// q (n each), g (3 each) and tau (n each), contiguous.
template <typename Scalar>
using BatchKernel = void (*)(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* tau, long count, Scalar* block) noexcept;
template <typename Scalar>
BatchKernel<Scalar> batchKernel(BatchPath path) noexcept;
}  // namespace detail

template <typename Scalar, int N>
Status compensationBatch(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws,
                         const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                         const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity,
                         typename BatchWorkspace<Scalar>::MatrixRef tau, BatchPath path) noexcept {
  const int n = chain.size();
  const Eigen::Index count = q.cols();
  if (ws.joints() != n || q.rows() != n || gravity.cols() != count || tau.rows() != n || tau.cols() != count) {
    if (tau.rows() == n) tau.setZero();
    return Status::SizeMismatch;
  }
  if (path == BatchPath::Auto) path = bestBatchPath();
  const detail::BatchKernel<Scalar> kernel = detail::batchKernel<Scalar>(path);
  if (!kernel) {
    tau.setZero();
    return Status::BadValue;  // a path this CPU cannot run: nothing computed
  }
  // Pack the chain as it is now (folded joints and payloads included).
  Scalar* p = ws.packed_.data();
  for (int i = 0; i < n; ++i, p += BatchWorkspace<Scalar>::kPackedPerJoint) {
    Eigen::Map<Matrix3<Scalar>> rotation(p);
    Eigen::Map<Vector3<Scalar>> position(p + 9), moment(p + 12);
    rotation = chain.fixedRotation(i);
    position = chain.fixedPosition(i);
    moment = chain.firstMoment(i);
    p[15] = chain.mass(i);
    p[16] = chain.jointType(i) == JointType::Revolute ? Scalar(1) : Scalar(0);
  }
  // The kernels read contiguous columns; Eigen::Ref of a plain matrix or a block of whole columns
  // is contiguous. Otherwise refuse rather than copy (which would allocate).
  if (q.outerStride() != n || gravity.outerStride() != 3 || tau.outerStride() != n) {
    tau.setZero();
    return Status::SizeMismatch;
  }
  Scalar* block = ws.block_.data();
  const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(block) % 64;
  if (misalignment) block += (64 - misalignment) / sizeof(Scalar);
  kernel(ws.packed_.data(), n, q.data(), gravity.data(), tau.data(), static_cast<long>(count), block);
  Status status = Status::Ok;
  if (q.allFinite() && gravity.allFinite() && tau.allFinite()) return status;  // the usual case: one pass each
  for (Eigen::Index k = 0; k < count; ++k) {
    if (!q.col(k).allFinite() || !gravity.col(k).allFinite()) {
      tau.col(k).setZero();
      status = Status::NonFiniteInput;
    } else if (!tau.col(k).allFinite()) {
      tau.col(k).setZero();
      if (status == Status::Ok) status = Status::NonFiniteResult;
    }
  }
  return status;
}

}  // namespace gravcomp
