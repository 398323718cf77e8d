#include "run_summary.hpp"

#include <cmath>
#include <cstdio>

namespace gravcomp::controller {

void RunSummary::add(std::int64_t state_utime, const gravcomp_lcm::lcmt_controller_status& status) noexcept {
  ++ticks_;
  if (first_utime_ < 0 || state_utime < first_utime_) first_utime_ = state_utime;
  if ((state_utime - first_utime_) * 1e-6 < settle_) return;
  ++samples_;
  for (int i = 0; i < joints_; ++i) {
    error_sq_[i] += status.position_error[i] * status.position_error[i];
    pd_sq_[i] += status.pd[i] * status.pd[i];
    total_sq_[i] += status.total[i] * status.total[i];
  }
}

void RunSummary::print(const char* mode, const gravcomp_lcm::lcmt_controller_status& last) const {
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  auto list = [&](const double* sums, bool share) {
    std::printf("[");
    for (int i = 0; i < joints_; ++i) {
      const double value = share ? (total_sq_[i] > 0 ? std::sqrt(pd_sq_[i] / total_sq_[i]) : 0.0) : std::sqrt(sums[i] / n);
      std::printf("%s%.6g", i ? "," : "", value);
    }
    std::printf("]");
  };
  std::printf("summary mode=%s ticks=%ld samples=%ld rms_error=", mode, ticks_, samples_);
  list(error_sq_, false);
  std::printf(" rms_total=");
  list(total_sq_, false);
  std::printf(" pd_share=");
  list(nullptr, true);
  std::printf(" rejected_nan=%d rejected_range=%d rejected_size=%d rejected_time=%d gaps=%ld longest_gap_ms=%.1f\n",
              last.rejected_nan, last.rejected_range, last.rejected_size, last.rejected_time, gaps_, longest_gap_ * 1e-3);
  std::fflush(stdout);
}

}  // namespace gravcomp::controller
