#pragma once
// The batch kernel, written once with GCC's vector extensions and compiled once per instruction
// set (batch_*.cpp): W configurations per vector, the recursion of compensation() lane by lane.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "gravcomp/fast_trig.hpp"

namespace gravcomp::detail::batch {

template <typename Scalar>
struct TrigConstants;
template <>
struct TrigConstants<double> {
  using Bits = std::uint64_t;
  static constexpr double kTwoOverPi = 0.6366197723675814, kRound = 6755399441055744.0;
  static constexpr double kHi = 1.5707963267341256, kMid = 6.077100506303966e-11, kLo = 2.0222662487959506e-21;
  static constexpr double kRange = kFastTrigRange;
  static constexpr int kSignShift = 62;
};
template <>
struct TrigConstants<float> {
  using Bits = std::uint32_t;
  static constexpr float kTwoOverPi = 0.636619772f, kRound = 12582912.0f;  // 1.5 * 2^23
  // pi/2 in three parts, the first two short enough that k times them is exact for |k| < 2^13.
  static constexpr float kHi = 1.5703125f, kMid = 4.837512969970703125e-4f, kLo = 7.54978995489188216e-8f;
  static constexpr float kRange = 8000.0f;
  static constexpr int kSignShift = 30;
};

// sin and cos of every lane of x; lanes beyond the range are left for the caller to redo.
template <typename V, typename VI, typename Scalar>
inline void sinCos(V x, V& sine, V& cosine) noexcept {
  using C = TrigConstants<Scalar>;
  const V shifted = x * C::kTwoOverPi + C::kRound;
  const V k = shifted - C::kRound;
  const VI quadrant = __builtin_bit_cast(VI, shifted) & 3;
  const V r = ((x - k * C::kHi) - k * C::kMid) - k * C::kLo;
  const V z = r * r;
  V s, c;
  if constexpr (sizeof(Scalar) == 8) {
    s = r + r * z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
        z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0)))))));
    c = 1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 +
        z * (1.0 / 479001600 + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0))))))));
  } else {
    s = r + r * z * (-1.0f / 6 + z * (1.0f / 120 + z * (-1.0f / 5040 + z * (1.0f / 362880 + z * (-1.0f / 39916800)))));
    c = 1.0f + z * (-0.5f + z * (1.0f / 24 + z * (-1.0f / 720 + z * (1.0f / 40320 + z * (-1.0f / 3628800 + z * (1.0f / 479001600))))));
  }
  const VI swap = VI{} - (quadrant & 1u);  // all ones where the quadrant is odd
  const VI s_bits = __builtin_bit_cast(VI, s), c_bits = __builtin_bit_cast(VI, c);
  VI sine_bits = (s_bits & ~swap) | (c_bits & swap);
  VI cosine_bits = (c_bits & ~swap) | (s_bits & swap);
  sine_bits ^= (quadrant & 2) << C::kSignShift;
  cosine_bits ^= ((quadrant + 1) & 2) << C::kSignShift;
  sine = __builtin_bit_cast(V, sine_bits);
  cosine = __builtin_bit_cast(V, cosine_bits);
}

// `count` configurations (columns of q, g and tau, contiguous), W at a time through `block`.
template <typename Scalar, int W>
void kernel(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* tau, long count, Scalar* block) noexcept {
  typedef Scalar V __attribute__((vector_size(W * sizeof(Scalar))));
  typedef typename TrigConstants<Scalar>::Bits VI __attribute__((vector_size(W * sizeof(Scalar))));
  using C = TrigConstants<Scalar>;
  V* const angle = reinterpret_cast<V*>(block);  // n vectors: q, then (revolute joints) cos
  V* const sine = angle + n;                      // n vectors
  V* const gravity = sine + n;                    // 3n vectors: gravity in each joint frame
  for (long start = 0; start < count; start += W) {
    const int lanes = static_cast<int>(count - start < W ? count - start : W);
    // Lanes in: joint i of configuration start + l.
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < W; ++l) angle[i][l] = l < lanes ? q[(start + l) * n + i] : Scalar(0);
    V gx, gy, gz;
    for (int l = 0; l < W; ++l) {
      const bool live = l < lanes;
      gx[l] = live ? g[(start + l) * 3 + 0] : Scalar(0);
      gy[l] = live ? g[(start + l) * 3 + 1] : Scalar(0);
      gz[l] = live ? g[(start + l) * 3 + 2] : Scalar(0);
    }
    // Forward: sines, then gravity into each joint frame.
    for (int i = 0; i < n; ++i) {
      const Scalar* joint = packed + i * 17;
      if (joint[16] != Scalar(0)) {
        V s, c;
        sinCos<V, VI, Scalar>(angle[i], s, c);
        for (int l = 0; l < W; ++l)
          if (!(std::abs(angle[i][l]) <= C::kRange)) {  // beyond the polynomial's range (or NaN): libm
            s[l] = std::sin(angle[i][l]);
            c[l] = std::cos(angle[i][l]);
          }
        sine[i] = s;
        angle[i] = c;  // from here on, a revolute joint's slot holds its cosine
      } else {
        sine[i] = V{} + Scalar(0);  // prismatic: q stays in angle[i]
      }
      const Scalar* f = joint;  // column-major: f[row + 3 * col]
      const V fx = f[0] * gx + f[1] * gy + f[2] * gz;  // F^T g
      const V fy = f[3] * gx + f[4] * gy + f[5] * gz;
      const V fz = f[6] * gx + f[7] * gy + f[8] * gz;
      if (joint[16] != Scalar(0)) {
        const V c = angle[i], s = sine[i];
        gx = c * fx + s * fy;
        gy = c * fy - s * fx;
      } else {
        gx = fx;
        gy = fy;
      }
      gz = fz;
      gravity[3 * i] = gx;
      gravity[3 * i + 1] = gy;
      gravity[3 * i + 2] = gz;
    }
    // Backward: distal first moment h (per lane) and mass (the same for every lane).
    V hx = V{} + Scalar(0), hy = hx, hz = hx;
    Scalar mass = 0;
    for (int i = n - 1; i >= 0; --i) {
      if (i + 1 < n) {
        const Scalar* next = packed + (i + 1) * 17;
        const Scalar* f = next;
        V ax, ay;
        if (next[16] != Scalar(0)) {
          const V c = angle[i + 1], s = sine[i + 1];
          ax = c * hx - s * hy;
          ay = s * hx + c * hy;
        } else {
          ax = hx;
          ay = hy;
        }
        const V az = hz;
        V px = V{} + next[9] * mass, py = V{} + next[10] * mass, pz = V{} + next[11] * mass;
        if (next[16] == Scalar(0)) {  // prismatic: the joint moves the origin along F's z
          const V d = angle[i + 1];  // a prismatic joint's slot still holds its position
          px += mass * f[6] * d;
          py += mass * f[7] * d;
          pz += mass * f[8] * d;
        }
        hx = f[0] * ax + f[3] * ay + f[6] * az + px;
        hy = f[1] * ax + f[4] * ay + f[7] * az + py;
        hz = f[2] * ax + f[5] * ay + f[8] * az + pz;
      }
      const Scalar* joint = packed + i * 17;
      hx += joint[12];
      hy += joint[13];
      hz += joint[14];
      mass += joint[15];
      const V& gx_i = gravity[3 * i];
      const V& gy_i = gravity[3 * i + 1];
      const V& gz_i = gravity[3 * i + 2];
      const V load = joint[16] != Scalar(0) ? hx * gy_i - hy * gx_i : mass * gz_i;
      for (int l = 0; l < lanes; ++l) tau[(start + l) * n + i] = -load[l];
    }
  }
}

}  // namespace gravcomp::detail::batch
