#pragma once
// compensationBatch and regressorBatch: G(q, g_B) and Y(q, g_B) for K configurations at once, vectorised across configurations
// (one SIMD lane per configuration: SSE2 on every x86-64, AVX2+FMA and AVX-512 where the CPU has
// them, chosen at run time; a portable path elsewhere). For sweeps, identification and sizing,
// where thousands of configurations share one chain. Each configuration's result is the single
// call's to rounding (the same recursions and the same polynomial sines, in another order of
// operations where FMA is used).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/regressor.hpp"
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
    // The kernels' vectors, 64-byte aligned: per joint, the compensation keeps q or cos, sin and
    // gravity (5); the regressor keeps cos, sin, the link frame's rotation and origin and the
    // joint axis in B (17).
    block_.resize(static_cast<std::size_t>(17 * joints_ + 1) * kMaxLanes + kMaxLanes);
  }
  int joints() const noexcept { return joints_; }

  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using ConstMatrixRef = Eigen::Ref<const Matrix>;
  using MatrixRef = Eigen::Ref<Matrix>;
  using ConstGravityRef = Eigen::Ref<const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>>;

  /// Per joint: fixed rotation (9, column-major), fixed position (3), first moment (3), mass,
  /// 1 for revolute or 0 for prismatic, link rotation (9, column-major; see Chain::linkRotation).
  static constexpr int kPackedPerJoint = 26;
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

/// The regressors of K holds side by side: Y is n x (4n K), and hold k's Y(Q.col(k), G.col(k))
/// (gravityRegressor()'s n x 4n matrix) is Y.middleCols(4 n k, 4 n). Q and G as for
/// compensationBatch. noexcept and allocation-free; the same statuses, a bad hold getting a zero
/// block.
template <typename Scalar, int N>
Status regressorBatch(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws,
                      const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                      const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity,
                      typename BatchWorkspace<Scalar>::MatrixRef y, BatchPath path = BatchPath::Auto) noexcept;

namespace detail {
// The kernels, one pair per instruction set (src/batch_*.cpp): `count` configurations, columns
// of q (n each) and g (3 each), contiguous; out is tau (n per configuration) or the regressors
// (4n^2 per configuration, already zeroed). They return true when every input and result was
// finite.
template <typename Scalar>
using BatchKernel = bool (*)(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* out, long count, Scalar* block) noexcept;
template <typename Scalar>
struct BatchKernels {
  BatchKernel<Scalar> compensation = nullptr, regressor = nullptr;
};
/// Both null for a path this CPU cannot run.
template <typename Scalar>
BatchKernels<Scalar> batchKernels(BatchPath path) noexcept;

// The chain as it is now (folded joints and payloads included), in the kernels' layout.
template <typename Scalar, int N>
void packChain(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws) noexcept {
  Scalar* p = ws.packed_.data();
  for (int i = 0; i < chain.size(); ++i, p += BatchWorkspace<Scalar>::kPackedPerJoint) {
    Eigen::Map<Matrix3<Scalar>> fixed_rotation(p), link_rotation(p + 17);
    Eigen::Map<Vector3<Scalar>> fixed_position(p + 9), first_moment(p + 12);
    fixed_rotation = chain.fixedRotation(i);
    fixed_position = chain.fixedPosition(i);
    first_moment = chain.firstMoment(i);
    p[15] = chain.mass(i);
    p[16] = chain.jointType(i) == JointType::Revolute ? Scalar(1) : Scalar(0);
    link_rotation = chain.linkRotation(i);
  }
}

// The kernels' lane block, 64-byte aligned inside the workspace.
template <typename Scalar>
Scalar* alignedBlock(BatchWorkspace<Scalar>& ws) noexcept {
  Scalar* block = ws.block_.data();
  const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(block) % 64;
  if (misalignment) block += (64 - misalignment) / sizeof(Scalar);
  return block;
}

// Zeroes the outputs of configurations with a non-finite input or result; the status says which.
// Only called when the kernel saw one.
template <typename Scalar, typename Out>
Status clearBadColumns(const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                       const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity, Out&& out, Eigen::Index per_column) noexcept {
  Status status = Status::Ok;
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    auto block = out.middleCols(k * per_column, per_column);
    if (!q.col(k).allFinite() || !gravity.col(k).allFinite()) {
      block.setZero();
      status = Status::NonFiniteInput;
    } else if (!block.allFinite()) {
      block.setZero();
      if (status == Status::Ok) status = Status::NonFiniteResult;
    }
  }
  return status;
}
}  // namespace detail

namespace detail {
// Both batch functions: check the sizes, pick the kernel, pack the chain, run, clear bad columns.
// Each configuration owns `per_column` columns of out.
template <typename Scalar, int N>
Status runBatch(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws, const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity, typename BatchWorkspace<Scalar>::MatrixRef out,
                Eigen::Index per_column, BatchKernel<Scalar> BatchKernels<Scalar>::*which, BatchPath path) noexcept {
  const int n = chain.size();
  const Eigen::Index count = q.cols();
  if (ws.joints() != n || q.rows() != n || gravity.cols() != count || out.rows() != n || out.cols() != per_column * count) {
    if (out.rows() == n) out.setZero();
    return Status::SizeMismatch;
  }
  const BatchKernel<Scalar> kernel = batchKernels<Scalar>(path).*which;
  if (!kernel) {
    out.setZero();
    return Status::BadValue;  // a path this CPU cannot run: nothing computed
  }
  // The kernels read contiguous columns; Eigen::Ref of a plain matrix or a block of whole columns
  // is contiguous. Otherwise refuse rather than copy (which would allocate).
  if (q.outerStride() != n || gravity.outerStride() != 3 || out.outerStride() != n) {
    out.setZero();
    return Status::SizeMismatch;
  }
  if (per_column > 1) out.setZero();  // the regressor kernel writes only the entries that can be nonzero
  packChain(chain, ws);
  if (kernel(ws.packed_.data(), n, q.data(), gravity.data(), out.data(), static_cast<long>(count), alignedBlock(ws))) return Status::Ok;
  return clearBadColumns<Scalar>(q, gravity, out, per_column);
}
}  // namespace detail

template <typename Scalar, int N>
Status compensationBatch(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws,
                         const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                         const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity,
                         typename BatchWorkspace<Scalar>::MatrixRef tau, BatchPath path) noexcept {
  return detail::runBatch(chain, ws, q, gravity, tau, 1, &detail::BatchKernels<Scalar>::compensation, path);
}

template <typename Scalar, int N>
Status regressorBatch(const Chain<Scalar, N>& chain, BatchWorkspace<Scalar>& ws,
                      const typename BatchWorkspace<Scalar>::ConstMatrixRef& q,
                      const typename BatchWorkspace<Scalar>::ConstGravityRef& gravity,
                      typename BatchWorkspace<Scalar>::MatrixRef y, BatchPath path) noexcept {
  return detail::runBatch(chain, ws, q, gravity, y, kParametersPerLink * chain.size(), &detail::BatchKernels<Scalar>::regressor, path);
}

}  // namespace gravcomp
