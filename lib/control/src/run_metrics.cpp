#include "gravcomp/control/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace gravcomp::control {

RunMetrics::RunMetrics(int joints, double settle_seconds)
    : settle_(settle_seconds), error_sq_(Eigen::VectorXd::Zero(joints)), pd_sq_(Eigen::VectorXd::Zero(joints)), total_sq_(Eigen::VectorXd::Zero(joints)) {}

void RunMetrics::add(const Output& out) noexcept {
  ++ticks_;
  if (!started_ || out.state_utime < first_utime_) first_utime_ = out.state_utime;
  started_ = true;
  if ((static_cast<double>(out.state_utime) - static_cast<double>(first_utime_)) * 1e-6 < settle_) return;
  if (out.torque.size() != total_sq_.size()) return;
  ++samples_;
  error_sq_.array() += out.position_error.array().square();
  pd_sq_.array() += out.pd.array().square();
  total_sq_.array() += out.torque.array().square();
}

void RunMetrics::noteGap(std::int64_t gap_us) noexcept {
  ++gaps_;
  longest_gap_ = std::max(longest_gap_, gap_us);
}

Eigen::VectorXd RunMetrics::rmsError() const { return (error_sq_ / std::max(1.0, static_cast<double>(samples_))).cwiseSqrt(); }
Eigen::VectorXd RunMetrics::rmsTorque() const { return (total_sq_ / std::max(1.0, static_cast<double>(samples_))).cwiseSqrt(); }
Eigen::VectorXd RunMetrics::pdShare() const {
  Eigen::VectorXd share(total_sq_.size());
  for (Eigen::Index i = 0; i < share.size(); ++i) share[i] = total_sq_[i] > 0 ? std::sqrt(pd_sq_[i] / total_sq_[i]) : 0.0;
  return share;
}

}  // namespace gravcomp::control
