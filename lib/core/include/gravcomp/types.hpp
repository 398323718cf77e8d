#pragma once
// Basic types shared by the whole library. Eigen and the standard library only.

#include <array>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace gravcomp {

/// Standard gravity, m/s^2: the default magnitude wherever one is assumed (the thesis used 9.8).
inline constexpr double kStandardGravity = 9.81;

/// Use as the link count N when the chain length is known only at run time.
inline constexpr int Dynamic = Eigen::Dynamic;

enum class JointType { Revolute, Prismatic };

/// Outcome of a per-tick computation ([[nodiscard]]: a status must be looked at). On anything
/// but Ok the outputs that have the right size are set to zero; a wrong-size output is left alone.
enum class [[nodiscard]] Status {
  Ok,
  SizeMismatch,      ///< a vector's length differs from the chain's joint count
  NonFiniteInput,    ///< q, gravity or another input holds NaN or infinity
  NonFiniteResult,   ///< finite inputs so large that the result overflowed
  BadIndex,          ///< a link index outside 0..n-1
  BadValue,          ///< a parameter that is not physical (e.g. a negative payload mass)
};

/// A short English name for a status, for logs and error messages.
const char* toString(Status status) noexcept;

/// Every error the library throws while building or loading a model.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A model that is not physical or not representable (bad mass, axis, inertia, joint type, ...).
class ModelError : public Error {
 public:
  using Error::Error;
};

/// An argument outside what a function accepts (a bad size, bound or option), found before any work.
class ArgumentError : public Error {
 public:
  using Error::Error;
};

template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar, int N>
using JointVector = Eigen::Matrix<Scalar, N, 1>;

namespace detail {
// Per-joint storage: a std::array for a fixed N (lives inline, never allocates), a std::vector
// sized once at construction for Dynamic.
template <typename T, int N>
using PerJoint = std::conditional_t<N == Dynamic, std::vector<T>, std::array<T, (N > 0 ? N : 1)>>;

template <typename T, int N>
void sizePerJoint(PerJoint<T, N>& storage, int n) {
  if constexpr (N == Dynamic) storage.resize(static_cast<std::size_t>(n));
}
}  // namespace detail

}  // namespace gravcomp
