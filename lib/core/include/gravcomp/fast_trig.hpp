#pragma once
// Sine and cosine of joint angles without libm's data-dependent branches: one Cody-Waite range
// reduction by pi/2 (pi/2 split into three parts, the first two of 33 bits so that k times them is
// exact for |k| < 2^20) and the Taylor polynomials of sin and cos on [-pi/4, pi/4] to degrees 15
// and 16 (truncation below 5e-17). Within kFastTrigRange the results are within a few units in the
// last place of libm's; outside it (and for non-finite angles) libm is used. Branch-free in the
// range, so a loop over joints vectorises.

#include <cmath>
#include <cstdint>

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

}  // namespace gravcomp
