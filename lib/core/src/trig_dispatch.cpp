// fastSinCos over arrays: the SSE2 form, or the AVX2+FMA one (trig_avx2.cpp) when the CPU has
// it, chosen once when the library loads.
#include "gravcomp/fast_trig.hpp"

namespace gravcomp {
namespace detail {
using SinCosDouble = void (*)(const double*, int, double*, double*) noexcept;
using SinCosFloat = void (*)(const float*, int, float*, float*) noexcept;
#if defined(__x86_64__) && defined(GRAVCOMP_BATCH_X86)
void sinCosArrayAvx2(const double* x, int n, double* sine, double* cosine) noexcept;
void sinCosArrayAvx2(const float* x, int n, float* sine, float* cosine) noexcept;
#endif

namespace {
template <typename Fn, typename Scalar>
Fn pickSinCos() noexcept {
#if defined(__x86_64__) && defined(GRAVCOMP_BATCH_X86)
  // This runs among the static initialisers, which in a shared libgravcomp may come before
  // libgcc's CPU detection: run it first (it does nothing the second time).
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return static_cast<Fn>(&sinCosArrayAvx2);
#endif
  return &sinCosArrayBaseline<Scalar>;
}
// Set during static initialisation; a call before that (from another library's static
// constructor) finds null and takes the baseline.
const SinCosDouble g_sin_cos_double = pickSinCos<SinCosDouble, double>();
const SinCosFloat g_sin_cos_float = pickSinCos<SinCosFloat, float>();
}  // namespace
}  // namespace detail

void fastSinCos(const double* x, int n, double* sine, double* cosine) noexcept {
  const detail::SinCosDouble fn = detail::g_sin_cos_double;
  (fn ? fn : &detail::sinCosArrayBaseline<double>)(x, n, sine, cosine);
}

void fastSinCos(const float* x, int n, float* sine, float* cosine) noexcept {
  const detail::SinCosFloat fn = detail::g_sin_cos_float;
  (fn ? fn : &detail::sinCosArrayBaseline<float>)(x, n, sine, cosine);
}

}  // namespace gravcomp
