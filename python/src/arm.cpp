#include "arm.hpp"

#include <utility>

namespace gravcomp::python {

Arm::Arm(ChainSpec spec, UrdfReading urdf, std::string source, Eigen::MatrixXd motor_map)
    : spec_(std::move(spec)),
      urdf_(std::move(urdf)),
      source_(std::move(source)),
      motor_map_(std::move(motor_map)),
      chain_(spec_),
      chain32_(spec_) {}

Chain<double, Dynamic> Arm::snapshot() const {
  const auto lock = readLock();
  return chain_;
}

Status Arm::setPayload(int link, double mass, const Eigen::Vector3d& com) {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  const Status status = chain_.setPayload(link, mass, com);
  if (status == Status::Ok) (void)chain32_.setPayload(link, static_cast<float>(mass), com.cast<float>());
  return status;
}

Status Arm::setFoldedJoint(int index, double value) {
  std::unique_lock<std::shared_mutex> lock(mutex_);
  const Status status = chain_.setFoldedJoint(index, value);
  if (status == Status::Ok) (void)chain32_.setFoldedJoint(index, static_cast<float>(value));
  return status;
}

int Arm::linkIndex(const std::string& name) const {
  const auto& names = chain_.linkNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace gravcomp::python
