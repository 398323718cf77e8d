// Arm.compensation_batch and Arm.regressor_batch: the library's batch kernels on numpy rows, with
// the GIL released while they run. A bad row raises ValueError naming the first and the count,
// never zeros.

#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

#include "arm.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "gravcomp/batch.hpp"

namespace gravcomp::python {
namespace {

// The gravity of every row as the kernels read it: 3 x K, column k = row k's g, in Q's dtype.
// Read in place when G is already (K, 3) of that dtype and contiguous.
template <typename Scalar>
struct RowGravity {
  std::optional<MatrixArg> matrix;  // keeps the caller's G alive while it is read in place
  std::vector<Scalar> copy;
  const Scalar* data = nullptr;
};

template <typename Scalar>
void readRowGravity(nb::handle g_in, Eigen::Index rows, const char* where, RowGravity<Scalar>& out) {
  if (isOneVector(g_in)) {
    const Eigen::Vector3d g = VectorArg(g_in, where, "G", 3).vector3();
    out.copy.resize(static_cast<std::size_t>(3 * rows));
    for (Eigen::Index k = 0; k < rows; ++k)
      for (int c = 0; c < 3; ++c) out.copy[static_cast<std::size_t>(3 * k + c)] = static_cast<Scalar>(g[c]);
    out.data = out.copy.data();
    return;
  }
  const MatrixArg& g = out.matrix.emplace(g_in, where, "G", rows, 3, true, true);
  if constexpr (std::is_same_v<Scalar, float>) {
    if (g.isFloat32()) {
      out.data = g.floats();
      return;
    }
  } else {
    if (!g.isFloat32()) {
      out.data = g.doubles();
      return;
    }
  }
  out.copy.resize(static_cast<std::size_t>(3 * rows));
  for (Eigen::Index k = 0; k < 3 * rows; ++k)
    out.copy[static_cast<std::size_t>(k)] = static_cast<Scalar>(g.isFloat32() ? double(g.floats()[k]) : g.doubles()[k]);
  out.data = out.copy.data();
}

// After a kernel reported a bad row: which rows, in one line.
template <typename Scalar>
[[noreturn]] void failRows(Status status, const Scalar* q, const Scalar* g, const Scalar* out, Eigen::Index rows, int n,
                           Eigen::Index per_row, const char* where) {
  Eigen::Index first = -1, bad = 0;
  for (Eigen::Index k = 0; k < rows; ++k) {
    bool finite = true;
    for (int i = 0; i < n; ++i) finite = finite && std::isfinite(q[k * n + i]);
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(g[k * 3 + c]);
    if (status == Status::NonFiniteResult && finite) {  // the kernel zeroed the rows that overflowed
      bool zero = true, gravity = false;
      for (Eigen::Index e = 0; e < per_row; ++e) zero = zero && out[k * per_row + e] == Scalar(0);
      for (int c = 0; c < 3; ++c) gravity = gravity || g[k * 3 + c] != Scalar(0);
      finite = !(zero && gravity);
    }
    if (!finite && first < 0) first = k;
    bad += finite ? 0 : 1;
  }
  if (status == Status::NonFiniteInput)
    fail(where, "row " + std::to_string(first) + " of Q or G holds NaN or infinity; " + std::to_string(bad) + " of " +
                    std::to_string(rows) + " rows are bad (non-finite input)");
  fail(where, std::string(toString(status)) + " (first bad row " + std::to_string(first) + ")");
}

template <typename Scalar, bool Regressor>
nb::object runBatch(const Arm& arm, const MatrixArg& q_arg, nb::handle g_in, const char* where) {
  const int n = arm.size();
  const Eigen::Index rows = q_arg.rows();
  const Scalar* q = reinterpret_cast<const Scalar*>(std::is_same_v<Scalar, float> ? static_cast<const void*>(q_arg.floats())
                                                                                  : static_cast<const void*>(q_arg.doubles()));
  RowGravity<Scalar> g;
  readRowGravity<Scalar>(g_in, rows, where, g);
  const Eigen::Index per_row = Regressor ? Eigen::Index(kParametersPerLink) * n * n : n;
  Scalar* out = nullptr;
  const std::size_t k = static_cast<std::size_t>(rows), joints = static_cast<std::size_t>(n);
  // The regressor kernel writes each hold's Y column-major: (4n, n) in C order, shown as (n, 4n).
  nb::object result = Regressor ? newArray<Scalar>({k, kParametersPerLink * joints, joints}, &out) : newArray<Scalar>({k, joints}, &out);
  if (Regressor) result = result.attr("swapaxes")(1, 2);
  if (rows == 0) return result;
  Status status;
  {
    nb::gil_scoped_release unlocked;
    const auto lock = arm.readLock();
    const auto& chain = [&]() -> const Chain<Scalar, Dynamic>& {
      if constexpr (std::is_same_v<Scalar, float>) return arm.chain32();
      else return arm.chain();
    }();
    BatchWorkspace<Scalar> ws(chain);
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    const Eigen::Map<const Matrix> q_map(q, n, rows);
    const Eigen::Map<const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>> g_map(g.data, 3, rows);
    Eigen::Map<Matrix> out_map(out, n, Regressor ? kParametersPerLink * n * rows : rows);
    status = Regressor ? regressorBatch(chain, ws, q_map, g_map, out_map) : compensationBatch(chain, ws, q_map, g_map, out_map);
  }
  if (status != Status::Ok) failRows(status, q, g.data, out, rows, n, per_row, where);
  return result;
}

template <bool Regressor>
nb::object batchOf(const Arm& arm, nb::handle q_in, nb::handle g_in, const char* where) {
  const MatrixArg q(q_in, where, "Q", -1, arm.size(), true, true);
  if (q.isFloat32()) return runBatch<float, Regressor>(arm, q, g_in, where);
  return runBatch<double, Regressor>(arm, q, g_in, where);
}

}  // namespace

nb::object compensationBatchOf(const Arm& arm, nb::handle q, nb::handle g) { return batchOf<false>(arm, q, g, "compensation_batch"); }
nb::object regressorBatchOf(const Arm& arm, nb::handle q, nb::handle g) { return batchOf<true>(arm, q, g, "regressor_batch"); }

}  // namespace gravcomp::python
