#pragma once
// What the controller commands: PD in joint space plus one gravity term, or a gravity term alone.
// SG and DG alone hold the arm with no feedback: the thesis's §5.1.2 test, DG holding any pose at
// any tilt while SG drifts once the base tips.

#include <cstdint>
#include <string_view>

namespace gravcomp::control {

/// The values are those of the status message's MODE_* constants.
enum class Mode : std::int8_t { PD = 0, PD_SG = 1, PD_DG = 2, DG = 3, PD_EXACT = 4, SG = 5 };

/// "pd", "pd+sg", "pd+dg", "dg", "sg", "pd+exact"; false (and `mode` untouched) for anything else.
[[nodiscard]] bool parseMode(std::string_view name, Mode& mode) noexcept;
const char* modeName(Mode mode) noexcept;
/// The names parseMode takes, comma-separated, for messages.
inline constexpr const char* kModeNames = "pd, pd+sg, pd+dg, dg, sg, pd+exact";

/// What the D term damps. The RAVEN software (mpos_PD_control) damps the velocity error
/// qdot_desired - qdot, so a moving target is not dragged back; absolute damping (-qdot) is the
/// textbook PD that lags a trajectory by Kp^-1 Kd qdot_desired.
enum class Damping : std::int8_t { VelocityError = 0, AbsoluteVelocity = 1 };

}  // namespace gravcomp::control
