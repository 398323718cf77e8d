#pragma once
// What a real arm has that its model lacks, as settings for a simulated one. "raven-ii" is what
// the thesis names as the difference between its model and the RAVEN II it ran on: joint friction,
// a noisy accelerometer read at 100 Hz and low-passed at 10 Hz by the controller, torques
// saturating at the motors' limits, and masses and centres of mass known only roughly. Not
// modelled: cable elasticity, the tool cable's drag on the carriage (the thesis's explanation for
// joint 3), backlash, stiction (the plant's Coulomb friction is smoothed at low speed).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/urdf_model_error.hpp"

namespace gravcomp::simbody {

struct RobotPreset {
  std::string name;
  Eigen::VectorXd coulomb, viscous;   ///< joint space: N m (N), N m s/rad (N s/m)
  double accel_noise = 0.0;           ///< m/s^2, standard deviation per axis
  double accel_rate = 100.0;          ///< Hz
  double controller_lowpass_hz = 0.0; ///< the controller's accelerometer low-pass (0: none)
  bool saturate = true;               ///< commands clipped at the URDF's effort limits
  bool model_error = false;           ///< the plant's masses differ from the controller's model
  InertialPerturbation perturbation;  ///< how (with model_error)
};

/// "raven-ii" (see the header comment) or "ideal" (none of it). Throws HarnessError otherwise.
RobotPreset robotPreset(const std::string& name);
/// The names robotPreset() takes, comma-separated.
inline constexpr const char* kPresetNames = "raven-ii, ideal";
/// The preset's settings, one line each, for printing at start.
std::vector<std::string> describe(const RobotPreset& preset);

}  // namespace gravcomp::simbody
