#include "robot_arguments.hpp"

#include <cmath>

#include "gravcomp/urdf_model_error.hpp"

namespace gravcomp::cli {

SimulatedRobot simulatedRobot(const CommandLine& o, const std::string& urdf_path, const UrdfOptions& urdf_options) {
  SimulatedRobot out;
  out.preset = simbody::robotPreset(o.count("preset") ? o.at("preset") : "ideal");
  InertialPerturbation& e = out.preset.perturbation;
  if (o.count("model-error")) {
    const std::string& seed = o.at("model-error");
    if (seed == "none") {
      out.preset.model_error = false;
    } else {
      const double value = parseNumbers("model-error", seed, 1)[0];
      if (value < 0 || value != std::floor(value) || value > 4294967295.0)
        throw UsageError("--model-error takes a seed (a whole number from 0 to 4294967295) or none, got '" + printable(seed) + "'");
      out.preset.model_error = true;
      e.seed = static_cast<unsigned>(value);
    }
  }
  if ((o.count("mass-spread") || o.count("com-offset")) && !out.preset.model_error)
    throw UsageError("--mass-spread and --com-offset need --model-error SEED (or --preset raven-ii)");
  e.mass_spread = numberOption(o, "mass-spread", e.mass_spread, false);
  if (e.mass_spread >= 1) throw UsageError("--mass-spread must be below 1 (a mass factor of U(1 - F, 1 + F))");
  e.com_offset = numberOption(o, "com-offset", e.com_offset, false);
  // --payload is an attachment now (attach_arguments.hpp): real mass welded at the tool.
  out.document = simbody::UrdfDocument{readUrdfText(urdf_path), "'" + urdf_path + "'"};
  if (out.preset.model_error) {
    const PerturbedUrdf perturbed = perturbInertials(out.document.xml, urdf_options, e, out.document.source);
    out.document.xml = perturbed.xml;
    out.document.source += " (with the model error)";
    for (const std::string& line : perturbed.description) out.model_lines.push_back("  " + line);
  }
  return out;
}

std::vector<std::string> describe(const SimulatedRobot& robot, const Eigen::MatrixXd& transmission) {
  std::vector<std::string> lines = simbody::describe(robot.preset, transmission);
  lines.insert(lines.end(), robot.model_lines.begin(), robot.model_lines.end());
  return lines;
}

}  // namespace gravcomp::cli
