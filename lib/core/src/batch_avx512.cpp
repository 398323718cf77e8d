// The batch kernels for Avx512 (this file is compiled with the instruction set's flags; the
// dispatch calls them only when the CPU has them).
#include "gravcomp/batch.hpp"

#include "batch_kernel.hpp"
#include "regressor_kernel.hpp"

namespace gravcomp::detail {
template <typename Scalar>
BatchKernels<Scalar> avx512Kernels() noexcept {
  constexpr int kLanes = 64 / sizeof(Scalar);
  return {&batch::kernel<Scalar, kLanes>, &batch::regressorKernel<Scalar, kLanes>};
}
template BatchKernels<double> avx512Kernels<double>() noexcept;
template BatchKernels<float> avx512Kernels<float>() noexcept;
}  // namespace gravcomp::detail
