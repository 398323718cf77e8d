// The batch kernels at the baseline instruction set (SSE2 on x86-64; whatever the target has
// elsewhere), and the dispatch.
#include "gravcomp/batch.hpp"

#include "batch_kernel.hpp"
#include "regressor_kernel.hpp"

namespace gravcomp {
namespace detail {
// Defined in batch_avx2.cpp and batch_avx512.cpp when the compiler can build them.
template <typename Scalar>
BatchKernels<Scalar> avx2Kernels() noexcept;
template <typename Scalar>
BatchKernels<Scalar> avx512Kernels() noexcept;

template <typename Scalar>
BatchKernels<Scalar> batchKernels(BatchPath path) noexcept {
  if (!batchPathAvailable(path)) return {};
  switch (path) {
    case BatchPath::Avx512: return avx512Kernels<Scalar>();
    case BatchPath::Avx2: return avx2Kernels<Scalar>();
    case BatchPath::Auto: return batchKernels<Scalar>(bestBatchPath());
    default: return batch::kernelsOfWidth<Scalar, 16>();
  }
}
template BatchKernels<double> batchKernels<double>(BatchPath) noexcept;
template BatchKernels<float> batchKernels<float>(BatchPath) noexcept;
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
