#pragma once
// The batch kernel, written once with GCC's vector extensions and compiled once per instruction
// set (batch_*.cpp): W configurations per vector, the recursion of compensation() lane by lane.

#include <cmath>
#include <cstdint>
#include <utility>

#include "gravcomp/batch.hpp"
#include "gravcomp/fast_trig.hpp"

namespace gravcomp::detail::batch {

// Values per joint in the packed chain (see BatchWorkspace).
inline constexpr int kStride = BatchWorkspace<double>::kPackedPerJoint;

// Lane l of the vector is p[l * stride] (zero past `lanes`), built in registers: writing the lanes
// to memory one by one and reading them back as a vector would stall on store forwarding.
template <typename V, int W, typename Scalar, std::size_t... L>
inline __attribute__((always_inline)) V gatherLanes(const Scalar* p, long stride, int lanes, std::index_sequence<L...>) noexcept {
  if (lanes == W) return V{p[static_cast<long>(L) * stride]...};
  return V{(static_cast<int>(L) < lanes ? p[static_cast<long>(L) * stride] : Scalar(0))...};
}

// Lanes in: out[i] holds row i of configurations start .. start + W - 1 (columns of `rows`).
// `finite` gathers x - x of every value: zero while all are finite, NaN from the first that is not.
template <typename V, int W, typename Scalar>
inline __attribute__((always_inline)) void loadLanes(V* out, int rows, const Scalar* columns, long start, int lanes, V& finite) noexcept {
  for (int i = 0; i < rows; ++i) {
    out[i] = gatherLanes<V, W>(columns + start * rows + i, rows, lanes, std::make_index_sequence<W>{});
    finite += out[i] - out[i];
  }
}

template <typename V, int W>
inline bool allLanesFinite(const V& finite) noexcept {
  for (int l = 0; l < W; ++l)
    if (finite[l] != finite[l]) return false;
  return true;
}

// sin and cos of a vector of angles, with libm in the lanes beyond the polynomial's range (or NaN).
template <typename V, typename VI, typename Scalar, int W>
inline __attribute__((always_inline)) void sinCosLanes(const V& angle, V& s, V& c) noexcept {
  detail::sinCos<V, VI, Scalar>(angle, s, c);
  for (int l = 0; l < W; ++l)
    if (!withinRange<V>(angle[l])) {  // no std:: functions here: see fast_trig.hpp
      Scalar sine_l, cosine_l;
      libmSinCos<V>(angle[l], sine_l, cosine_l);
      s[l] = sine_l;
      c[l] = cosine_l;
    }
}

// `count` configurations (columns of q, g and tau, contiguous), W at a time through `block`.
// True when every input and result was finite (the usual case, with no second pass over them).
template <typename Scalar, int W>
bool kernel(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* tau, long count, Scalar* block) noexcept {
  typedef Scalar V __attribute__((vector_size(W * sizeof(Scalar))));
  typedef typename detail::TrigConstants<Scalar>::Bits VI __attribute__((vector_size(W * sizeof(Scalar))));
  V* const angle = reinterpret_cast<V*>(block);  // n vectors: q, then (revolute joints) cos
  V* const sine = angle + n;                      // n vectors
  V* const gravity = sine + n;                    // 3n vectors: gravity in each joint frame
  V finite = V{} + Scalar(0);
  for (long start = 0; start < count; start += W) {
    const int lanes = static_cast<int>(count - start < W ? count - start : W);
    loadLanes<V, W>(angle, n, q, start, lanes, finite);
    V g_in[3] = {};
    loadLanes<V, W>(g_in, 3, g, start, lanes, finite);
    V gx = g_in[0], gy = g_in[1], gz = g_in[2];
    // Forward: sines, then gravity into each joint frame.
    for (int i = 0; i < n; ++i) {
      const Scalar* joint = packed + i * kStride;
      if (joint[16] != Scalar(0)) {
        V s, c;
        sinCosLanes<V, VI, Scalar, W>(angle[i], s, c);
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
        const Scalar* next = packed + (i + 1) * kStride;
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
      const Scalar* joint = packed + i * kStride;
      hx += joint[12];
      hy += joint[13];
      hz += joint[14];
      mass += joint[15];
      const V& gx_i = gravity[3 * i];
      const V& gy_i = gravity[3 * i + 1];
      const V& gz_i = gravity[3 * i + 2];
      const V load = joint[16] != Scalar(0) ? hx * gy_i - hy * gx_i : mass * gz_i;
      finite += load - load;
      for (int l = 0; l < lanes; ++l) tau[(start + l) * n + i] = -load[l];
    }
  }
  return allLanesFinite<V, W>(finite);
}

}  // namespace gravcomp::detail::batch
