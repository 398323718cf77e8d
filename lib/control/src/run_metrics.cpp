#include "gravcomp/control/run_metrics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace gravcomp::control {

namespace {
Eigen::VectorXd rms(const Eigen::VectorXd& sum_sq, long samples) { return (sum_sq / std::max(1.0, static_cast<double>(samples))).cwiseSqrt(); }
Eigen::VectorXd share(const Eigen::VectorXd& part_sq, const Eigen::VectorXd& total_sq) {
  Eigen::VectorXd out(total_sq.size());
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = total_sq[i] > 0 ? std::sqrt(part_sq[i] / total_sq[i]) : 0.0;
  return out;
}
}  // namespace

RunMetrics::RunMetrics(int joints, double settle_seconds, const Eigen::MatrixXd& transmission)
    : settle_(settle_seconds), error_sq_(Eigen::VectorXd::Zero(joints)), pd_sq_(Eigen::VectorXd::Zero(joints)), total_sq_(Eigen::VectorXd::Zero(joints)) {
  if (transmission.size() == 0) return;
  if (transmission.rows() != joints || transmission.cols() != joints) throw ConfigError("the metrics' transmission must be n x n");
  motor_from_joint_ = transmission.inverse().transpose();
  if (!motor_from_joint_.allFinite()) throw ConfigError("the metrics' transmission must be invertible");
  motor_pd_ = motor_total_ = motor_pd_sq_ = motor_total_sq_ = Eigen::VectorXd::Zero(joints);
}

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
  tool_sq_ += (out.tool_target - out.tool_position).squaredNorm();
  if (motor_from_joint_.size() == 0) return;
  motor_pd_.noalias() = motor_from_joint_ * out.pd;
  motor_total_.noalias() = motor_from_joint_ * out.torque;
  motor_pd_sq_.array() += motor_pd_.array().square();
  motor_total_sq_.array() += motor_total_.array().square();
}

void RunMetrics::noteGap(std::int64_t gap_us) noexcept {
  ++gaps_;
  longest_gap_ = std::max(longest_gap_, gap_us);
}

Eigen::VectorXd RunMetrics::rmsError() const { return rms(error_sq_, samples_); }
Eigen::VectorXd RunMetrics::rmsTorque() const { return rms(total_sq_, samples_); }
Eigen::VectorXd RunMetrics::pdShare() const { return share(pd_sq_, total_sq_); }
double RunMetrics::rmsToolError() const { return std::sqrt(tool_sq_ / std::max(1.0, static_cast<double>(samples_))); }
Eigen::VectorXd RunMetrics::motorRmsTorque() const { return motor_from_joint_.size() ? rms(motor_total_sq_, samples_) : Eigen::VectorXd(); }
Eigen::VectorXd RunMetrics::motorPdShare() const { return motor_from_joint_.size() ? share(motor_pd_sq_, motor_total_sq_) : Eigen::VectorXd(); }

}  // namespace gravcomp::control
