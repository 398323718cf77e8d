#pragma once
// gravcomp.Arm: a chain as Python holds it. The chain in double and its float32 mirror, kept equal
// (payloads, folded joints) under one lock per arm: calls read under a shared lock, set_payload and
// set_folded_joint write under the exclusive one, so a thread pool can batch on one arm while
// another thread changes its payload.

#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/chain_spec.hpp"

namespace gravcomp::python {

class Arm {
 public:
  /// How a URDF was read (UrdfOptions' fields, kept here so that the module builds without urdfdom).
  struct UrdfReading {
    std::string xml;  ///< the URDF text the spec came from; empty for a built-in model
    std::string tip, base;
    bool strict = false;
  };
  /// `source` names the model in messages; `motor_map`: motor torques = motor_map * joint torques,
  /// for a model with a known transmission (else empty).
  Arm(ChainSpec spec, UrdfReading urdf, std::string source, Eigen::MatrixXd motor_map);
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  const ChainSpec& spec() const noexcept { return spec_; }
  const UrdfReading& urdf() const noexcept { return urdf_; }
  const std::string& source() const noexcept { return source_; }
  const Eigen::MatrixXd& motorMap() const noexcept { return motor_map_; }
  int size() const noexcept { return chain_.size(); }

  /// Readers: the chain as it is now, unchanged while the lock is held.
  std::shared_lock<std::shared_mutex> readLock() const { return std::shared_lock<std::shared_mutex>(mutex_); }
  const Chain<double, Dynamic>& chain() const noexcept { return chain_; }
  const Chain<float, Dynamic>& chain32() const noexcept { return chain32_; }
  /// A copy of the chain as it is now (for long computations that should not block writers).
  Chain<double, Dynamic> snapshot() const;

  /// Both chains, or neither: the status of the double chain's call.
  Status setPayload(int link, double mass, const Eigen::Vector3d& com);
  Status setFoldedJoint(int index, double value);
  /// The chain link named `name`, -1 when there is none.
  int linkIndex(const std::string& name) const;

 private:
  ChainSpec spec_;
  UrdfReading urdf_;
  std::string source_;
  Eigen::MatrixXd motor_map_;
  mutable std::shared_mutex mutex_;
  Chain<double, Dynamic> chain_;
  Chain<float, Dynamic> chain32_;
};

}  // namespace gravcomp::python
