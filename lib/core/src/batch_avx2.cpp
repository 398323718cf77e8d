// The batch kernels for Avx2 (this file is compiled with the instruction set's flags; the
// dispatch calls them only when the CPU has them).
#include "gravcomp/batch.hpp"

#include "batch_kernel.hpp"
#include "regressor_kernel.hpp"

namespace gravcomp::detail {
template <typename Scalar>
BatchKernels<Scalar> avx2Kernels() noexcept {
  return batch::kernelsOfWidth<Scalar, 32>();
}
template BatchKernels<double> avx2Kernels<double>() noexcept;
template BatchKernels<float> avx2Kernels<float>() noexcept;
}  // namespace gravcomp::detail
