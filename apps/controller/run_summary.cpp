#include "run_summary.hpp"

#include <cstdio>

namespace gravcomp::controller {
namespace {
void printList(const Eigen::VectorXd& values) {
  std::printf("[");
  for (Eigen::Index i = 0; i < values.size(); ++i) std::printf("%s%.6g", i ? "," : "", values[i]);
  std::printf("]");
}
}  // namespace

void printSummary(const char* mode, const control::RunMetrics& metrics, const control::Output& last, bool payload) {
  std::printf("summary mode=%s ticks=%ld samples=%ld rms_error=", mode, metrics.ticks(), metrics.samples());
  printList(metrics.rmsError());
  std::printf(" rms_total=");
  printList(metrics.rmsTorque());
  std::printf(" pd_share=");
  printList(metrics.pdShare());
  const control::Counters& c = last.counters;
  std::printf(" rejected_nan=%lld rejected_range=%lld rejected_size=%lld rejected_time=%lld gaps=%ld longest_gap_ms=%.1f rejected_limits=%lld",
              static_cast<long long>(c.non_finite_input), static_cast<long long>(c.out_of_range), static_cast<long long>(c.size_mismatch),
              static_cast<long long>(c.bad_time), metrics.gaps(), metrics.longestGapUs() * 1e-3, static_cast<long long>(c.beyond_limits));
  if (payload) {
    std::printf(" payload_state=%s payload_mass=%.6g payload_com=", control::payloadStateName(last.payload_state), last.payload_mass);
    printList(last.payload_com);
    std::printf(" payload_sigma=");
    printList(last.payload_sigma);
  }
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace gravcomp::controller
