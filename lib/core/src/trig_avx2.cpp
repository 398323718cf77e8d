// fastSinCos over arrays with AVX2+FMA: 4 doubles or 8 floats per vector. This file is compiled
// with those flags; trig_dispatch.cpp calls it only when the CPU has them.
#include <immintrin.h>

#include "gravcomp/fast_trig.hpp"

namespace gravcomp::detail {
namespace {
typedef double V4 __attribute__((vector_size(32)));
typedef std::uint64_t V4I __attribute__((vector_size(32)));
typedef float V8 __attribute__((vector_size(32)));
typedef std::uint32_t V8I __attribute__((vector_size(32)));

// The first m (1..3) doubles at p in a vector, the rest zero, from registers: a padded buffer
// would stall on store forwarding.
__m256d loadFirst(const double* p, int m) noexcept {
  const __m128d low = m >= 2 ? _mm_loadu_pd(p) : _mm_load_sd(p);
  const __m128d high = m == 3 ? _mm_load_sd(p + 2) : _mm_setzero_pd();
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(low), high, 1);
}

void storeFirst(double* p, __m256d v, int m) noexcept {
  const __m128d low = _mm256_castpd256_pd128(v);
  if (m >= 2) {
    _mm_storeu_pd(p, low);
  } else {
    _mm_store_sd(p, low);
  }
  if (m == 3) _mm_store_sd(p + 2, _mm256_extractf128_pd(v, 1));
}
}  // namespace

void sinCosArrayAvx2(const double* x, int n, double* sine, double* cosine) noexcept {
  const int start = wholeVectors<V4, V4I>(x, n, sine, cosine);
  if (start < n) {  // 1 to 3 angles, in one vector
    const int rest = n - start;
    V4 s, c;
    sinCos<V4, V4I, double>(__builtin_bit_cast(V4, loadFirst(x + start, rest)), s, c);
    storeFirst(sine + start, __builtin_bit_cast(__m256d, s), rest);
    storeFirst(cosine + start, __builtin_bit_cast(__m256d, c), rest);
    redoBeyondRange<V4>(x + start, rest, sine + start, cosine + start);
  }
}

void sinCosArrayAvx2(const float* x, int n, float* sine, float* cosine) noexcept {
  const int start = wholeVectors<V8, V8I>(x, n, sine, cosine);
  if (start == n) return;
  // 1 to 7 floats, padded in a vector (no baseline helper here: see fast_trig.hpp).
  const int rest = n - start;
  V8 angle{}, s, c;
  for (int l = 0; l < rest; ++l) angle[l] = x[start + l];
  sinCos<V8, V8I, float>(angle, s, c);
  for (int l = 0; l < rest; ++l) {
    sine[start + l] = s[l];
    cosine[start + l] = c[l];
  }
  redoBeyondRange<V8>(x + start, rest, sine + start, cosine + start);
}

}  // namespace gravcomp::detail
