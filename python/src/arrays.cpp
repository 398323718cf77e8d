#include "arrays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "numpy_api.hpp"

namespace gravcomp::python {
namespace {

std::string valueText(double value) {
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

std::string dtypeName(PyArrayObject* array) {
  const nb::object dtype = nb::handle(reinterpret_cast<PyObject*>(array)).attr("dtype");
  return nb::steal<nb::str>(PyObject_Str(dtype.ptr())).c_str();
}

std::string typeName(nb::handle object) { return nb::type_name(object.type()).c_str(); }

bool isSequence(nb::handle object) { return PyList_Check(object.ptr()) || PyTuple_Check(object.ptr()); }

std::string shapeText(Eigen::Index rows, Eigen::Index cols) {
  return "(" + (rows >= 0 ? std::to_string(rows) : std::string("K")) + ", " + std::to_string(cols) + ")";
}

}  // namespace

void fail(const char* where, const std::string& what) { throw nb::value_error((std::string(where) + ": " + what).c_str()); }

bool isOneVector(nb::handle object) {
  if (PyArray_Check(object.ptr())) return PyArray_NDIM(reinterpret_cast<PyArrayObject*>(object.ptr())) == 1;
  if (!isSequence(object)) return false;
  return PySequence_Fast_GET_SIZE(object.ptr()) > 0 && PyNumber_Check(PySequence_Fast_ITEMS(object.ptr())[0]);
}

VectorArg::VectorArg(nb::handle object, const char* where, const char* name, Eigen::Index size) {
  if (PyArray_Check(object.ptr())) {
    auto* array = reinterpret_cast<PyArrayObject*>(object.ptr());
    if (PyArray_TYPE(array) != NPY_DOUBLE)
      fail(where, std::string(name) + " has dtype " + dtypeName(array) + "; gravcomp takes float64 (" + name + ".astype(float))");
    if (PyArray_NDIM(array) != 1) fail(where, std::string(name) + " has " + std::to_string(PyArray_NDIM(array)) + " dimensions; it is a vector");
    if (!PyArray_ISNOTSWAPPED(array)) fail(where, std::string(name) + " is not in this machine's byte order (" + name + ".astype(float))");
    size_ = static_cast<Eigen::Index>(PyArray_DIM(array, 0));
    const auto* first = static_cast<const char*>(PyArray_DATA(array));
    const npy_intp stride = PyArray_STRIDE(array, 0);
    if ((stride == static_cast<npy_intp>(sizeof(double)) || size_ <= 1) && PyArray_ISALIGNED(array)) {
      data_ = reinterpret_cast<const double*>(first);
    } else {
      copy_.resize(static_cast<std::size_t>(size_));
      for (Eigen::Index k = 0; k < size_; ++k) std::memcpy(&copy_[static_cast<std::size_t>(k)], first + k * stride, sizeof(double));
      data_ = copy_.data();
    }
  } else if (isSequence(object)) {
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
    fail(where, std::string(name) + " must be a numpy float64 array or a list of numbers, not " + typeName(object));
  }
  if (size >= 0 && size_ != size)
    fail(where, std::string(name) + " has " + std::to_string(size_) + " entries; it needs " + std::to_string(size));
  for (Eigen::Index k = 0; k < size_; ++k)
    if (!std::isfinite(data_[k])) fail(where, std::string(name) + "[" + std::to_string(k) + "] is " + valueText(data_[k]) + " (non-finite input)");
}

MatrixArg::MatrixArg(nb::handle object, const char* where, const char* name, Eigen::Index rows, Eigen::Index cols,
                     bool allow_float32, bool allow_nonfinite)
    : cols_(cols) {
  if (PyArray_Check(object.ptr())) {
    array_ = nb::borrow(object);
  } else if (isSequence(object)) {  // numpy's own conversion, so that nested lists read as they do in numpy
    PyObject* converted = PyArray_FromAny(object.ptr(), PyArray_DescrFromType(NPY_DOUBLE), 0, 0, NPY_ARRAY_CARRAY_RO, nullptr);
    if (!converted) {
      const nb::python_error error;
      fail(where, std::string(name) + " is not an array of numbers (" + error.what() + ")");
    }
    array_ = nb::steal(converted);
  } else {
    fail(where, std::string(name) + " must be a numpy array or a list of rows, not " + typeName(object));
  }
  auto* array = reinterpret_cast<PyArrayObject*>(array_.ptr());
  float32_ = PyArray_TYPE(array) == NPY_FLOAT;
  if (PyArray_TYPE(array) != NPY_DOUBLE && !(allow_float32 && float32_))
    fail(where, std::string(name) + " has dtype " + dtypeName(array) + "; it must be float64" + (allow_float32 ? " or float32" : ""));
  if (PyArray_NDIM(array) != 2)
    fail(where, std::string(name) + " has " + std::to_string(PyArray_NDIM(array)) + " dimensions; it must be " + shapeText(rows, cols));
  rows_ = static_cast<Eigen::Index>(PyArray_DIM(array, 0));
  if (static_cast<Eigen::Index>(PyArray_DIM(array, 1)) != cols || (rows >= 0 && rows_ != rows))
    fail(where, std::string(name) + " has shape (" + std::to_string(PyArray_DIM(array, 0)) + ", " + std::to_string(PyArray_DIM(array, 1)) +
                    "); it must be " + shapeText(rows, cols));
  if (!PyArray_ISNOTSWAPPED(array)) fail(where, std::string(name) + " is not in this machine's byte order (" + name + ".astype(float))");
  if (!PyArray_IS_C_CONTIGUOUS(array) || !PyArray_ISALIGNED(array)) {  // a view: one aligned C-ordered copy, same dtype
    PyObject* copy = PyArray_NewCopy(array, NPY_CORDER);
    if (!copy) throw nb::python_error();
    array_ = nb::steal(copy);
    array = reinterpret_cast<PyArrayObject*>(copy);
  }
  data_ = PyArray_DATA(array);
  if (allow_nonfinite) return;
  for (Eigen::Index k = 0; k < rows_ * cols; ++k) {
    const double value = float32_ ? double(floats()[k]) : doubles()[k];
    if (!std::isfinite(value))
      fail(where, std::string(name) + "[" + std::to_string(k / cols) + ", " + std::to_string(k % cols) + "] is " + valueText(value) +
                      " (non-finite input)");
  }
}

template <typename Scalar>
nb::object newArray(std::initializer_list<std::size_t> shape, Scalar** data) {
  npy_intp dims[NPY_MAXDIMS];
  int ndim = 0;
  for (std::size_t extent : shape) dims[ndim++] = static_cast<npy_intp>(extent);
  const int type = std::is_same_v<Scalar, float> ? NPY_FLOAT : std::is_same_v<Scalar, std::int64_t> ? NPY_INT64 : NPY_DOUBLE;
  PyObject* array = PyArray_EMPTY(ndim, dims, type, 0);
  if (!array) throw nb::python_error();
  *data = static_cast<Scalar*>(PyArray_DATA(reinterpret_cast<PyArrayObject*>(array)));
  return nb::steal(array);
}
template nb::object newArray<double>(std::initializer_list<std::size_t>, double**);
template nb::object newArray<float>(std::initializer_list<std::size_t>, float**);
template nb::object newArray<std::int64_t>(std::initializer_list<std::size_t>, std::int64_t**);

namespace {
template <typename Scalar>
nb::object vectorCopy(const std::vector<Scalar>& v) {
  Scalar* out = nullptr;
  nb::object array = newArray<Scalar>({v.size()}, &out);
  std::copy(v.begin(), v.end(), out);
  return array;
}
}  // namespace

nb::object toArray(const std::vector<double>& v) { return vectorCopy(v); }
nb::object toArray(const std::vector<std::int64_t>& v) { return vectorCopy(v); }

nb::object toArray(const Eigen::VectorXd& v) {
  double* out = nullptr;
  nb::object array = newArray<double>({static_cast<std::size_t>(v.size())}, &out);
  Eigen::Map<Eigen::VectorXd>(out, v.size()) = v;
  return array;
}

nb::object toArray(const Eigen::MatrixXd& m) {
  double* out = nullptr;
  nb::object array = newArray<double>({static_cast<std::size_t>(m.rows()), static_cast<std::size_t>(m.cols())}, &out);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out, m.rows(), m.cols()) = m;
  return array;
}

}  // namespace gravcomp::python
