// The batch kernel for Avx2 (this file is compiled with the instruction set's flags; the
// dispatch calls it only when the CPU has them).
#include "gravcomp/batch.hpp"

#include "batch_kernel.hpp"

namespace gravcomp::detail {
namespace {
template <typename Scalar>
void run(const Scalar* packed, int n, const Scalar* q, const Scalar* g, Scalar* tau, long count, Scalar* block) noexcept {
  batch::kernel<Scalar, 32 / sizeof(Scalar)>(packed, n, q, g, tau, count, block);
}
}  // namespace

template <typename Scalar>
BatchKernel<Scalar> avx2Kernel() noexcept {
  return &run<Scalar>;
}
template BatchKernel<double> avx2Kernel<double>() noexcept;
template BatchKernel<float> avx2Kernel<float>() noexcept;
}  // namespace gravcomp::detail
