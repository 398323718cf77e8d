#include "arrays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gravcomp::python {
namespace {

using Array = nb::ndarray<nb::ro, nb::device::cpu>;

std::string dtypeName(nb::dlpack::dtype dtype) {
  const char* kind = "an unknown";
  switch (static_cast<nb::dlpack::dtype_code>(dtype.code)) {
    case nb::dlpack::dtype_code::Int: kind = "int"; break;
    case nb::dlpack::dtype_code::UInt: kind = "uint"; break;
    case nb::dlpack::dtype_code::Float: kind = "float"; break;
    case nb::dlpack::dtype_code::Complex: kind = "complex"; break;
    case nb::dlpack::dtype_code::Bool: return "bool";
    default: return "an unsupported dtype";
  }
  return std::string(kind) + std::to_string(dtype.bits);
}

std::string valueText(double value) {
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

// The caller's object as an array on the CPU, or false when it is not one.
bool asArray(nb::handle object, Array& array) {
  return nb::ndarray_check(object) && nb::try_cast<Array>(object, array, false);
}

// A list or tuple of anything else: numpy's own conversion, so that nested lists work as they do
// in numpy. Raises ValueError (numpy's message) when it is not numbers.
Array convertedSequence(nb::handle object, const char* where, const char* name) {
  nb::object converted;
  try {
    converted = nb::module_::import_("numpy").attr("asarray")(object, nb::arg("dtype") = "float64");
  } catch (const nb::python_error& error) {
    fail(where, std::string(name) + " is not an array of numbers (" + error.what() + ")");
  }
  Array array;
  if (!asArray(converted, array)) fail(where, std::string(name) + " is not an array of numbers");
  return array;
}

}  // namespace

void fail(const char* where, const std::string& what) { throw nb::value_error((std::string(where) + ": " + what).c_str()); }

VectorArg::VectorArg(nb::handle object, const char* where, const char* name, Eigen::Index size) {
  if (PyList_Check(object.ptr()) || PyTuple_Check(object.ptr())) {
    const Py_ssize_t count = PySequence_Fast_GET_SIZE(object.ptr());
    copy_.resize(static_cast<std::size_t>(count));
    PyObject** items = PySequence_Fast_ITEMS(object.ptr());
    for (Py_ssize_t k = 0; k < count; ++k) {
      const double value = PyFloat_AsDouble(items[k]);
      if (value == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        fail(where, std::string(name) + "[" + std::to_string(k) + "] is not a number");
      }
      copy_[static_cast<std::size_t>(k)] = value;
    }
    data_ = copy_.data();
    size_ = static_cast<Eigen::Index>(count);
  } else {
    if (!asArray(object, array_))
      fail(where, std::string(name) + " must be a numpy float64 array or a list of numbers, not " +
                      nb::type_name(object.type()).c_str());
    if (array_.dtype() != nb::dtype<double>())
      fail(where, std::string(name) + " has dtype " + dtypeName(array_.dtype()) + "; gravcomp takes float64 (" + name +
                      ".astype(float))");
    if (array_.ndim() != 1) fail(where, std::string(name) + " has " + std::to_string(array_.ndim()) + " dimensions; it is a vector");
    size_ = static_cast<Eigen::Index>(array_.shape(0));
    const std::int64_t stride = size_ > 1 ? array_.stride(0) : 1;
    const double* first = static_cast<const double*>(array_.data());
    if (stride == 1) {
      data_ = first;
    } else {
      copy_.resize(static_cast<std::size_t>(size_));
      for (Eigen::Index k = 0; k < size_; ++k) copy_[static_cast<std::size_t>(k)] = first[k * stride];
      data_ = copy_.data();
    }
  }
  if (size >= 0 && size_ != size)
    fail(where, std::string(name) + " has " + std::to_string(size_) + " entries; it needs " + std::to_string(size));
  for (Eigen::Index k = 0; k < size_; ++k)
    if (!std::isfinite(data_[k])) fail(where, std::string(name) + "[" + std::to_string(k) + "] is " + valueText(data_[k]) + " (non-finite input)");
}

MatrixArg::MatrixArg(nb::handle object, const char* where, const char* name, Eigen::Index rows, Eigen::Index cols,
                     bool allow_float32, bool allow_nonfinite)
    : cols_(cols) {
  if (!asArray(object, array_)) {
    if (!PyList_Check(object.ptr()) && !PyTuple_Check(object.ptr()))
      fail(where, std::string(name) + " must be a numpy array or a list of rows, not " + nb::type_name(object.type()).c_str());
    array_ = convertedSequence(object, where, name);
  }
  float32_ = array_.dtype() == nb::dtype<float>();
  if (array_.dtype() != nb::dtype<double>() && !(allow_float32 && float32_))
    fail(where, std::string(name) + " has dtype " + dtypeName(array_.dtype()) + "; it must be float64" + (allow_float32 ? " or float32" : ""));
  if (array_.ndim() != 2)
    fail(where, std::string(name) + " has " + std::to_string(array_.ndim()) + " dimensions; it must be (" +
                    (rows >= 0 ? std::to_string(rows) : std::string("K")) + ", " + std::to_string(cols) + ")");
  rows_ = static_cast<Eigen::Index>(array_.shape(0));
  if (static_cast<Eigen::Index>(array_.shape(1)) != cols || (rows >= 0 && rows_ != rows))
    fail(where, std::string(name) + " has shape (" + std::to_string(array_.shape(0)) + ", " + std::to_string(array_.shape(1)) +
                    "); it must be (" + (rows >= 0 ? std::to_string(rows) : std::string("K")) + ", " + std::to_string(cols) + ")");
  const bool contiguous = (rows_ <= 1 || array_.stride(0) == cols) && (cols <= 1 || array_.stride(1) == 1);
  const auto read = [&](auto* first, auto& copy) {
    using Scalar = std::remove_const_t<std::remove_pointer_t<decltype(first)>>;
    if (contiguous) return first;
    copy.resize(static_cast<std::size_t>(rows_ * cols));
    for (Eigen::Index r = 0; r < rows_; ++r)
      for (Eigen::Index c = 0; c < cols; ++c)
        copy[static_cast<std::size_t>(r * cols + c)] = first[r * array_.stride(0) + c * array_.stride(1)];
    return static_cast<const Scalar*>(copy.data());
  };
  if (float32_) {
    floats_ = read(static_cast<const float*>(array_.data()), copy32_);
  } else {
    doubles_ = read(static_cast<const double*>(array_.data()), copy_);
  }
  if (allow_nonfinite) return;
  for (Eigen::Index k = 0; k < rows_ * cols; ++k) {
    const double value = float32_ ? double(floats_[k]) : doubles_[k];
    if (!std::isfinite(value))
      fail(where, std::string(name) + "[" + std::to_string(k / cols) + ", " + std::to_string(k % cols) + "] is " + valueText(value) +
                      " (non-finite input)");
  }
}

template <typename Scalar>
nb::ndarray<nb::numpy, Scalar> newArray(std::initializer_list<std::size_t> shape, Scalar** data,
                                        std::initializer_list<std::int64_t> strides) {
  std::size_t count = 1;
  for (std::size_t extent : shape) count *= extent;
  Scalar* memory = new Scalar[count > 0 ? count : 1]();
  nb::capsule owner(memory, [](void* p) noexcept { delete[] static_cast<Scalar*>(p); });
  *data = memory;
  return nb::ndarray<nb::numpy, Scalar>(memory, shape, owner, strides);
}
template nb::ndarray<nb::numpy, double> newArray<double>(std::initializer_list<std::size_t>, double**, std::initializer_list<std::int64_t>);
template nb::ndarray<nb::numpy, float> newArray<float>(std::initializer_list<std::size_t>, float**, std::initializer_list<std::int64_t>);
template nb::ndarray<nb::numpy, std::int64_t> newArray<std::int64_t>(std::initializer_list<std::size_t>, std::int64_t**,
                                                                      std::initializer_list<std::int64_t>);

namespace {
template <typename Scalar>
nb::ndarray<nb::numpy, Scalar> vectorCopy(const std::vector<Scalar>& v) {
  Scalar* out = nullptr;
  auto array = newArray<Scalar>({v.size()}, &out);
  std::copy(v.begin(), v.end(), out);
  return array;
}
}  // namespace

nb::ndarray<nb::numpy, double> toArray(const std::vector<double>& v) { return vectorCopy(v); }
nb::ndarray<nb::numpy, std::int64_t> toArray(const std::vector<std::int64_t>& v) { return vectorCopy(v); }

nb::ndarray<nb::numpy, double> toArray(const Eigen::VectorXd& v) {
  double* out = nullptr;
  auto array = newArray<double>({static_cast<std::size_t>(v.size())}, &out);
  Eigen::Map<Eigen::VectorXd>(out, v.size()) = v;
  return array;
}

nb::ndarray<nb::numpy, double> toArray(const Eigen::MatrixXd& m) {
  double* out = nullptr;
  auto array = newArray<double>({static_cast<std::size_t>(m.rows()), static_cast<std::size_t>(m.cols())}, &out);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out, m.rows(), m.cols()) = m;
  return array;
}

}  // namespace gravcomp::python
