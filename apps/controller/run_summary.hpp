#pragma once
// The one line gravcomp-controller prints at exit:
// "summary mode=... ticks=... samples=... rms_error=[...] rms_total=[...] pd_share=[...] rejected_... gaps=... longest_gap_ms=... rejected_limits=..."
// and, with --payload-estimation, " payload_state=... payload_mass=... payload_com=[...] payload_sigma=[...]".

#include "gravcomp/control/run_metrics.hpp"

namespace gravcomp::controller {

void printSummary(const char* mode, const control::RunMetrics& metrics, const control::Output& last, bool payload = false);

}  // namespace gravcomp::controller
