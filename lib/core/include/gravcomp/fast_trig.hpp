#pragma once
// Sine and cosine of joint angles without libm's data-dependent branches: one Cody-Waite range
// reduction by pi/2 (pi/2 split into three parts, the first two of 33 bits so that k times them is
// exact for |k| < 2^20) and the Taylor polynomials of sin and cos on [-pi/4, pi/4] to degrees 15
// and 16 (truncation below 5e-17). Within kFastTrigRange the results are within a few units in the
// last place of libm's; outside it (and for non-finite angles) libm is used. Branch-free in the
// range, so a loop over joints vectorises.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace gravcomp {

/// |x| (rad) up to which fastSinCos uses its own polynomial (k = round(2x/pi) < 2^16).
inline constexpr double kFastTrigRange = 1.0e5;

namespace detail {

// sin and cos for |x| <= kFastTrigRange, branch-free.
inline void sinCosInRange(double x, double& sine, double& cosine) noexcept {
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kPio2Hi = 1.5707963267341256, kPio2Mid = 6.077100506303966e-11, kPio2Lo = 2.0222662487959506e-21;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double shifted = x * kTwoOverPi + kRound;
  const double k = shifted - kRound;
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);  // the low bits of the mantissa are k mod 2^51
  const std::uint64_t quadrant = bits & 3u;
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double z = r * r;
  const double s = r + r * z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                   z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0)))))));
  const double c = 1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 +
                   z * (1.0 / 479001600 + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0))))))));
  // Quadrant q: sin x = (sin r, cos r, -sin r, -cos r)[q], cos x = (cos r, -sin r, -cos r, sin r)[q],
  // chosen with masks and sign bits, not branches.
  std::uint64_t s_bits, c_bits;
  std::memcpy(&s_bits, &s, sizeof s_bits);
  std::memcpy(&c_bits, &c, sizeof c_bits);
  const std::uint64_t swap = 0u - (quadrant & 1u);
  std::uint64_t sine_bits = (s_bits & ~swap) | (c_bits & swap);
  std::uint64_t cosine_bits = (c_bits & ~swap) | (s_bits & swap);
  sine_bits ^= (quadrant & 2u) << 62;
  cosine_bits ^= ((quadrant + 1u) & 2u) << 62;
  std::memcpy(&sine, &sine_bits, sizeof sine);
  std::memcpy(&cosine, &cosine_bits, sizeof cosine);
}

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
