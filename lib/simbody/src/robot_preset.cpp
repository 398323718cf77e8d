#include "gravcomp/simbody/robot_preset.hpp"

#include <cstdio>

#include "gravcomp/simbody/harness.hpp"

namespace gravcomp::simbody {
namespace {
std::string list(const Eigen::VectorXd& v) {
  std::string out;
  char number[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(number, sizeof number, "%s%g", i ? ", " : "", v[i]);
    out += number;
  }
  return out.empty() ? "none" : out;
}
}  // namespace

RobotPreset robotPreset(const std::string& name) {
  RobotPreset p;
  p.name = name;
  if (name == "ideal") {
    p.saturate = true;
    return p;
  }
  if (name != "raven-ii") throw HarnessError("unknown preset '" + name + "' (" + kPresetNames + ")");
  // Joint space: shoulder and elbow N m, insertion N (the thesis's Chapter 5 arm).
  p.coulomb = Eigen::Vector3d(0.3, 0.3, 1.5);
  p.viscous = Eigen::Vector3d(0.02, 0.02, 0.5);
  p.accel_noise = 0.02;
  p.accel_rate = 100.0;
  p.controller_lowpass_hz = 10.0;
  p.model_error = true;
  p.perturbation.seed = 1;
  p.perturbation.mass_spread = 0.1;
  p.perturbation.com_offset = 0.005;
  return p;
}

std::vector<std::string> describe(const RobotPreset& p) {
  char line[256];
  std::vector<std::string> out;
  out.push_back("preset " + p.name);
  out.push_back("Coulomb friction (joint space, N m or N): " + list(p.coulomb));
  out.push_back("viscous friction (joint space, N m s/rad or N s/m): " + list(p.viscous));
  std::snprintf(line, sizeof line, "accelerometer: %g m/s^2 RMS noise per axis at %g Hz; controller low-pass %g Hz%s", p.accel_noise,
                p.accel_rate, p.controller_lowpass_hz, p.controller_lowpass_hz > 0 ? " (the controller's --lowpass-hz)" : " (none)");
  out.push_back(line);
  out.push_back(p.saturate ? "torques saturate at the actuators' limits (the URDF's effort limits unless --max-torque)" : "torques do not saturate");
  if (p.model_error) {
    std::snprintf(line, sizeof line, "model error: masses x U(%g, %g), COMs +-%g mm per axis, seed %u%s", 1 - p.perturbation.mass_spread,
                  1 + p.perturbation.mass_spread, p.perturbation.com_offset * 1e3, p.perturbation.seed,
                  p.perturbation.payload > 0 ? (", payload " + std::to_string(p.perturbation.payload) + " kg").c_str() : "");
    out.push_back(line);
  } else {
    out.push_back("model error: none (the plant has the controller's masses)");
  }
  out.push_back("not modelled: cable elasticity, the tool cable's drag on the carriage, backlash, stiction");
  return out;
}

}  // namespace gravcomp::simbody
