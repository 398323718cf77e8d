#pragma once
#include "gravcomp/types.hpp"

namespace gravcomp::control {

/// A controller configuration that cannot be used (wrong sizes, non-finite gains, no torque
/// limit, ...). Thrown only while building; nothing per tick throws.
class ConfigError : public Error {
 public:
  using Error::Error;
};

}  // namespace gravcomp::control
