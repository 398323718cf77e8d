// The batch kernels for Avx512 (this file is compiled with the instruction set's flags; the
// dispatch calls them only when the CPU has them).
#include "gravcomp/batch.hpp"

#include "batch_kernel.hpp"
#include "regressor_kernel.hpp"

namespace gravcomp::detail {
template <typename Scalar>
BatchKernels<Scalar> avx512Kernels() noexcept {
  return batch::kernelsOfWidth<Scalar, 64>();
}
template BatchKernels<double> avx512Kernels<double>() noexcept;
template BatchKernels<float> avx512Kernels<float>() noexcept;
}  // namespace gravcomp::detail
