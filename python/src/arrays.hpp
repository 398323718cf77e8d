#pragma once
// numpy in, numpy out, checked at the boundary: a wrong shape, dtype or a NaN raises ValueError
// with one line naming the argument, never zeros. Contiguous float64 inputs are read in place.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nanobind/nanobind.h>

namespace gravcomp::python {

namespace nb = nanobind;

/// Raises ValueError "<where>: <what>".
[[noreturn]] void fail(const char* where, const std::string& what);

/// A read-only float64 vector argument: a numpy float64 array of one dimension, or a list or tuple
/// of numbers. Read in place when it is a contiguous array (the caller's argument outlives the call).
class VectorArg {
 public:
  /// Checks `object` as the argument `name` of `where`, of length `size` (any length for -1),
  /// every entry finite.
  VectorArg(nb::handle object, const char* where, const char* name, Eigen::Index size);
  Eigen::Index size() const noexcept { return size_; }
  Eigen::Map<const Eigen::VectorXd> map() const noexcept { return {data_, size_}; }
  Eigen::Vector3d vector3() const noexcept { return Eigen::Vector3d(data_[0], data_[1], data_[2]); }

 private:
  std::vector<double> copy_;
  const double* data_ = nullptr;
  Eigen::Index size_ = 0;
};

/// A read-only matrix argument of float64 (or float32 where allowed), rows x cols in C order
/// (cols fixed, rows any when -1), every entry finite unless `allow_nonfinite` (the batch calls
/// find the bad rows themselves to name them). Copied only when not C-contiguous or not an array.
class MatrixArg {
 public:
  MatrixArg(nb::handle object, const char* where, const char* name, Eigen::Index rows, Eigen::Index cols,
            bool allow_float32, bool allow_nonfinite);
  Eigen::Index rows() const noexcept { return rows_; }
  Eigen::Index cols() const noexcept { return cols_; }
  bool isFloat32() const noexcept { return float32_; }
  /// Row-major data: entry (r, c) at r * cols + c.
  const double* doubles() const noexcept { return static_cast<const double*>(data_); }
  const float* floats() const noexcept { return static_cast<const float*>(data_); }

 private:
  nb::object array_;  // a C-contiguous array: the caller's, or a converted copy
  const void* data_ = nullptr;
  Eigen::Index rows_ = 0, cols_ = 0;
  bool float32_ = false;
};

/// True when `object` is a numpy array of one dimension, or a list or tuple whose first item is a
/// number: a single vector where a matrix of rows is also accepted.
bool isOneVector(nb::handle object);

/// A new C-contiguous numpy array of `shape` (uninitialized: every caller writes all of it or raises); `data` receives where to write.
template <typename Scalar>
nb::object newArray(std::initializer_list<std::size_t> shape, Scalar** data);

/// A copy as a numpy array.
nb::object toArray(const Eigen::VectorXd& v);
nb::object toArray(const Eigen::MatrixXd& m);
nb::object toArray(const std::vector<double>& v);
nb::object toArray(const std::vector<std::int64_t>& v);

}  // namespace gravcomp::python
