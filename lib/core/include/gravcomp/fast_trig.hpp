#pragma once
// Sine and cosine of joint angles without libm's data-dependent branches: one Cody-Waite range
// reduction by pi/2 (pi/2 split into three parts, the first two of 33 bits so that k times them is
// exact for |k| < 2^20) and minimax polynomials of sin and cos on [-pi/4, pi/4] of degrees 13
// and 14 (fdlibm's coefficients; float: Taylor to degrees 11 and 12). Within kFastTrigRange the results are within a few units in the
// last place of libm's; outside it (and for non-finite angles) libm is used. Branch-free in the
// range, so a loop over joints vectorises.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace gravcomp {

/// |x| (rad) up to which fastSinCos uses its own polynomial (k = round(2x/pi) < 2^16).
inline constexpr double kFastTrigRange = 1.0e5;

namespace detail {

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

// sin and cos of x for |x| within TrigConstants<Scalar>::kRange: V is Scalar itself, or a GCC
// vector of them (VI the unsigned integers of the same width), so one code serves the single
// call and every SIMD lane; angles beyond the range are left for the caller to redo.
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
    // fdlibm's minimax coefficients on [-pi/4, pi/4] (error below 2^-58), each polynomial in two
    // halves so that its dependent chain is four steps instead of six.
    const V z3 = z * z * z;
    const V sin_low = -1.66666666666666324348e-01 + z * (8.33333333332248946124e-03 + z * -1.98412698298579493134e-04);
    const V sin_high = 2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
    s = r + r * z * (sin_low + z3 * sin_high);
    const V cos_low = 4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05);
    const V cos_high = -2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11);
    c = 1.0 - 0.5 * z + z * z * (cos_low + z3 * cos_high);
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

inline void sinCosInRange(double x, double& sine, double& cosine) noexcept { sinCos<double, std::uint64_t, double>(x, sine, cosine); }

}  // namespace detail

/// sin(x) and cos(x): the polynomial within kFastTrigRange, libm outside it or for a non-finite x.
inline void fastSinCos(double x, double& sine, double& cosine) noexcept {
  if (std::abs(x) <= kFastTrigRange) {
    detail::sinCosInRange(x, sine, cosine);
  } else {
    sine = std::sin(x);
    cosine = std::cos(x);
  }
}

/// sin and cos of n angles at once, a vector of them at a time (no step depends on another, so
/// the polynomials overlap across joints); libm for angles beyond the range or non-finite. Uses
/// AVX2+FMA when the CPU has them (4 doubles or 8 floats per vector), else SSE2's 2 or 4. x, sine
/// and cosine each hold n values and must not overlap. Allocation-free and lock-free.
void fastSinCos(const double* x, int n, double* sine, double* cosine) noexcept;
void fastSinCos(const float* x, int n, float* sine, float* cosine) noexcept;

namespace detail {
// The helpers below are templates on the vector type V even where they do not use it, so that
// each instruction set's file (compiled with its own flags) instantiates its own copies: a shared
// copy of the AVX2 file's build could otherwise be the one the linker keeps for every caller. For
// the same reason they call no inline library function (std::abs, std::sin(float)), only builtins.

/// |x| <= the range (false for NaN), without std::abs.
template <typename V, typename Scalar>
inline bool withinRange(Scalar x) noexcept {
  return x <= TrigConstants<Scalar>::kRange && x >= -TrigConstants<Scalar>::kRange;
}

/// libm's sin and cos through the builtins (std::sin(float) is an inline library function).
template <typename V, typename Scalar>
inline void libmSinCos(Scalar x, Scalar& sine, Scalar& cosine) noexcept {
  if constexpr (sizeof(Scalar) == 8) {
    sine = __builtin_sin(x);
    cosine = __builtin_cos(x);
  } else {
    sine = __builtin_sinf(x);
    cosine = __builtin_cosf(x);
  }
}

/// libm for those of the m angles at x that the polynomial does not cover (beyond its range, NaN).
template <typename V, typename Scalar>
inline void redoBeyondRange(const Scalar* x, int m, Scalar* sine, Scalar* cosine) noexcept {
  for (int l = 0; l < m; ++l)
    if (!withinRange<V>(x[l])) libmSinCos<V>(x[l], sine[l], cosine[l]);
}

/// sin and cos of the `lanes` angles at x (a vector's worth): the polynomial's results in s and
/// c, or libm's where an angle is beyond the range or NaN (a vector compare, so the usual case
/// costs no branch per angle).
template <typename V, typename Scalar>
inline void storeSinCos(V angle, V s, V c, const Scalar* x, int lanes, Scalar* sine, Scalar* cosine) noexcept {
  constexpr Scalar kRange = TrigConstants<Scalar>::kRange;
  const auto inside = (angle <= kRange) & (angle >= -kRange);  // all ones where inside; NaN is not
  auto all = inside[0];
  for (int l = 1; l < static_cast<int>(sizeof(V) / sizeof(Scalar)); ++l) all &= inside[l];
  std::memcpy(sine, &s, lanes * sizeof(Scalar));
  std::memcpy(cosine, &c, lanes * sizeof(Scalar));
  if (!all) redoBeyondRange<V>(x, lanes, sine, cosine);
}

/// Every whole vector V of the n angles at x; returns where the tail starts.
template <typename V, typename VI, typename Scalar>
inline int wholeVectors(const Scalar* x, int n, Scalar* sine, Scalar* cosine) noexcept {
  constexpr int kLanes = sizeof(V) / sizeof(Scalar);
  V angle, s, c;
  int start = 0;
  for (; start + kLanes <= n; start += kLanes) {
    std::memcpy(&angle, x + start, sizeof angle);
    sinCos<V, VI, Scalar>(angle, s, c);
    storeSinCos(angle, s, c, x + start, kLanes, sine + start, cosine + start);
  }
  return start;
}

/// The array form at the baseline instruction set (SSE2 on x86-64, or plain scalars elsewhere).
template <typename Scalar>
inline void sinCosArrayBaseline(const Scalar* x, int n, Scalar* sine, Scalar* cosine) noexcept {
  typedef Scalar V __attribute__((vector_size(16)));
  typedef typename TrigConstants<Scalar>::Bits VI __attribute__((vector_size(16)));
  int start = wholeVectors<V, VI>(x, n, sine, cosine);
  using Bits = typename TrigConstants<Scalar>::Bits;
  for (; start < n; ++start) {  // the tail one at a time: padding a vector costs more (store forwarding)
    if (std::abs(x[start]) <= TrigConstants<Scalar>::kRange) {
      sinCos<Scalar, Bits, Scalar>(x[start], sine[start], cosine[start]);
    } else {
      sine[start] = std::sin(x[start]);
      cosine[start] = std::cos(x[start]);
    }
  }
}
}  // namespace detail

}  // namespace gravcomp
