#pragma once
// The regressor's batch kernel, written once with GCC's vector extensions and compiled once per
// instruction set (batch_*.cpp) beside the compensation's: W holds per vector, gravityRegressor()'s
// kinematics lane by lane, then each lane's entries written into its own n x 4n block.

#include "batch_kernel.hpp"

namespace gravcomp::detail::batch {

template <typename Scalar, int W>
bool regressorKernel(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* y, long count, Scalar* block) noexcept {
  typedef Scalar V __attribute__((vector_size(W * sizeof(Scalar))));
  typedef typename detail::TrigConstants<Scalar>::Bits VI __attribute__((vector_size(W * sizeof(Scalar))));
  // Per joint: q (then cos for a revolute joint), sin, then its link frame's rotation in B (9,
  // column-major), its joint frame's origin in B (3) and axis in B (3).
  V* const angle = reinterpret_cast<V*>(block);
  V* const sine = angle + n;
  V* const frames = sine + n;
  constexpr int kFrame = 15;
  const long per_hold = 4L * n * n;
  V finite = V{} + Scalar(0);  // see loadLanes
  for (long start = 0; start < count; start += W) {
    const int lanes = static_cast<int>(count - start < W ? count - start : W);
    loadLanes<V, W>(angle, n, q, start, lanes, finite);
    V gravity[3] = {};
    loadLanes<V, W>(gravity, 3, g, start, lanes, finite);
    // Forward kinematics: R (rotation of J_i in B, column-major) and p (its origin).
    V r[9], p[3];
    for (int k = 0; k < 9; ++k) r[k] = V{} + Scalar(k % 4 == 0 ? 1 : 0);
    p[0] = p[1] = p[2] = V{} + Scalar(0);
    for (int i = 0; i < n; ++i) {
      const Scalar* joint = packed + i * kStride;
      const Scalar* f = joint;  // f[row + 3 * col]
      const bool revolute = joint[16] != Scalar(0);
      V offset[3];  // J_i's origin in J_{i-1}
      for (int a = 0; a < 3; ++a) offset[a] = V{} + joint[9 + a];
      V local[9];  // J_i's rotation in J_{i-1}: F Rz(q), or F
      if (revolute) {
        V s, c;
        sinCosLanes<V, VI, Scalar, W>(angle[i], s, c);
        for (int a = 0; a < 3; ++a) {
          local[a] = c * f[a] + s * f[3 + a];
          local[3 + a] = c * f[3 + a] - s * f[a];
          local[6 + a] = V{} + f[6 + a];
        }
      } else {
        for (int k = 0; k < 9; ++k) local[k] = V{} + f[k];
        for (int a = 0; a < 3; ++a) offset[a] += f[6 + a] * angle[i];
      }
      for (int a = 0; a < 3; ++a) p[a] += r[a] * offset[0] + r[3 + a] * offset[1] + r[6 + a] * offset[2];
      V next[9];
      for (int col = 0; col < 3; ++col)
        for (int a = 0; a < 3; ++a)
          next[3 * col + a] = r[a] * local[3 * col] + r[3 + a] * local[3 * col + 1] + r[6 + a] * local[3 * col + 2];
      for (int k = 0; k < 9; ++k) r[k] = next[k];
      // The link frame: R times the link rotation L.
      V* frame = frames + kFrame * i;
      const Scalar* link = joint + 17;
      for (int col = 0; col < 3; ++col)
        for (int a = 0; a < 3; ++a)
          frame[3 * col + a] = r[a] * link[3 * col] + r[3 + a] * link[3 * col + 1] + r[6 + a] * link[3 * col + 2];
      for (int a = 0; a < 3; ++a) {
        frame[9 + a] = p[a];
        frame[12 + a] = r[6 + a];
      }
    }
    // The entries: row i, for the links j >= i beyond joint i.
    const V gx = gravity[0], gy = gravity[1], gz = gravity[2];
    for (int i = 0; i < n; ++i) {
      const V* at_i = frames + kFrame * i;
      const V zx = at_i[12], zy = at_i[13], zz = at_i[14];
      Scalar* row = y + start * per_hold + i;  // lane l's entry (i, c) is row[l * per_hold + c * n]
      if (packed[i * kStride + 16] == Scalar(0)) {  // prismatic: -axis . g per kilogram
        const V per_kg = -(zx * gx + zy * gy + zz * gz);
        finite += per_kg - per_kg;
        for (int j = i; j < n; ++j)
          for (int l = 0; l < lanes; ++l) row[l * per_hold + 4L * j * n] = per_kg[l];
        continue;
      }
      const V lx = gy * zz - gz * zy, ly = gz * zx - gx * zz, lz = gx * zy - gy * zx;  // g x axis
      for (int j = i; j < n; ++j) {
        const V* at_j = frames + kFrame * j;
        V entry[4];
        entry[0] = -((at_j[9] - at_i[9]) * lx + (at_j[10] - at_i[10]) * ly + (at_j[11] - at_i[11]) * lz);
        for (int c = 0; c < 3; ++c) entry[1 + c] = -(at_j[3 * c] * lx + at_j[3 * c + 1] * ly + at_j[3 * c + 2] * lz);
        finite += (entry[0] - entry[0]) + (entry[1] - entry[1]) + (entry[2] - entry[2]) + (entry[3] - entry[3]);
        for (int l = 0; l < lanes; ++l)
          for (int c = 0; c < 4; ++c) row[l * per_hold + (4L * j + c) * n] = entry[c][l];
      }
    }
  }
  return allLanesFinite<V, W>(finite);
}

// Both kernels for vectors of `Bytes` bytes: what each instruction set's file returns.
template <typename Scalar, int Bytes>
BatchKernels<Scalar> kernelsOfWidth() noexcept {
  constexpr int kLanes = Bytes / static_cast<int>(sizeof(Scalar));
  return {&kernel<Scalar, kLanes>, &regressorKernel<Scalar, kLanes>};
}

}  // namespace gravcomp::detail::batch
