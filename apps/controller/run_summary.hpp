#pragma once
// Running metrics of a controller run (thesis §5.0.1): RMS joint errors, RMS total effort and the PD
// term's share of it, per joint, over the ticks after a settling time. Printed as one line at exit.

#include <cstdint>
#include <string>

#include "gravcomp_lcm/lcmt_controller_status.hpp"
#include "gravcomp_lcm/lcmt_joint_state.hpp"

namespace gravcomp::controller {

class RunSummary {
 public:
  RunSummary(int joints, double settle_seconds) : joints_(joints), settle_(settle_seconds) {}
  /// One tick's status; state_utime in microseconds on the plant clock. Allocation-free.
  void add(std::int64_t state_utime, const gravcomp_lcm::lcmt_controller_status& status) noexcept;
  void noteGap(std::int64_t gap_us) noexcept { gaps_ += 1; longest_gap_ = gap_us > longest_gap_ ? gap_us : longest_gap_; }
  /// "summary mode=... ticks=... rms_error=[...] rms_total=[...] pd_share=[...] ..." on stdout.
  void print(const char* mode, const gravcomp_lcm::lcmt_controller_status& last) const;

 private:
  int joints_;
  double settle_;
  std::int64_t first_utime_ = -1;
  long samples_ = 0, ticks_ = 0, gaps_ = 0;
  std::int64_t longest_gap_ = 0;
  static constexpr int kMaxJoints = gravcomp_lcm::lcmt_joint_state::MAX_JOINTS;  // the size of every joint array in the messages
  double error_sq_[kMaxJoints] = {}, pd_sq_[kMaxJoints] = {}, total_sq_[kMaxJoints] = {};
};

}  // namespace gravcomp::controller
