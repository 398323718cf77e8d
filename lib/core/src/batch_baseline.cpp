// The batch kernel at the baseline instruction set (SSE2 on x86-64; whatever the target has
// elsewhere), and the dispatch.
#include "gravcomp/batch.hpp"

#include "batch_kernel.hpp"

namespace gravcomp {
namespace detail {
// Defined in batch_avx2.cpp and batch_avx512.cpp when the compiler can build them.
template <typename Scalar>
BatchKernel<Scalar> avx2Kernel() noexcept;
template <typename Scalar>
BatchKernel<Scalar> avx512Kernel() noexcept;

namespace {
template <typename Scalar>
void baseline(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* tau, long count, Scalar* block) noexcept {
  batch::kernel<Scalar, 16 / sizeof(Scalar)>(packed, n, q, g, tau, count, block);
}
}  // namespace

template <typename Scalar>
BatchKernel<Scalar> batchKernel(BatchPath path) noexcept {
  if (!batchPathAvailable(path)) return nullptr;
  switch (path) {
    case BatchPath::Avx512: return avx512Kernel<Scalar>();
    case BatchPath::Avx2: return avx2Kernel<Scalar>();
    case BatchPath::Auto: return batchKernel<Scalar>(bestBatchPath());
    default: return &baseline<Scalar>;
  }
}
template BatchKernel<double> batchKernel<double>(BatchPath) noexcept;
template BatchKernel<float> batchKernel<float>(BatchPath) noexcept;
}  // namespace detail

bool batchPathAvailable(BatchPath path) noexcept {
  switch (path) {
    case BatchPath::Auto:
    case BatchPath::Portable: return true;
#if defined(__x86_64__) && defined(GRAVCOMP_BATCH_X86)
    case BatchPath::Sse2: return true;
    case BatchPath::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case BatchPath::Avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
    default: return false;
  }
}

BatchPath bestBatchPath() noexcept {
  if (batchPathAvailable(BatchPath::Avx512)) return BatchPath::Avx512;
  if (batchPathAvailable(BatchPath::Avx2)) return BatchPath::Avx2;
  if (batchPathAvailable(BatchPath::Sse2)) return BatchPath::Sse2;
  return BatchPath::Portable;
}

const char* batchPathName(BatchPath path) noexcept {
  switch (path) {
    case BatchPath::Auto: return "auto";
    case BatchPath::Portable: return "portable";
    case BatchPath::Sse2: return "sse2";
    case BatchPath::Avx2: return "avx2";
    case BatchPath::Avx512: return "avx512";
  }
  return "?";
}

}  // namespace gravcomp
