#include "gravcomp/identify_run.hpp"

#include <algorithm>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"

namespace gravcomp {
namespace {

// Held out: 5-fold cross-validation (the mounting as found on all holds), given enough holds.
constexpr int kFolds = 5;
constexpr std::size_t kFewestHoldsToHoldOut = 10;

// The accelerometer's mounting R_BS and bias: as given, or estimated with the masses.
void findSensor(Chain<double, Dynamic>& chain, const std::vector<identification::Hold>& holds, const identification::Settings& settings,
                const IdentifyOptions& options, IdentifyOutcome& out) {
  out.sensor_rpy = options.sensor_rpy;
  out.sensor_rotation = rotationFromRpy(out.sensor_rpy[0], out.sensor_rpy[1], out.sensor_rpy[2]);
  out.mounting_estimated = options.estimate_mounting;
  out.bias_estimated = options.estimate_bias;
  if (!out.mounting_estimated && !out.bias_estimated) return;
  identification::MountingSettings ms;
  ms.estimate_rotation = out.mounting_estimated;
  ms.estimate_bias = out.bias_estimated;
  ms.initial_rotation = out.sensor_rotation;
  out.mounting = identification::estimateMounting(chain, holds, settings, ms);
  out.sensor_rotation = out.mounting.rotation;
  out.sensor_bias = out.mounting.bias;
  out.sensor_rpy = rpyFromRotation(out.sensor_rotation);
}

// Residuals per joint, before and after, straight from the holds.
void residualsPerJoint(Chain<double, Dynamic>& chain, const std::vector<identification::Hold>& holds,
                       const identification::Settings& settings, IdentifyOutcome& out) {
  const int n = chain.size();
  const identification::MassIdentifier<Dynamic> nominal_model(chain, settings);
  out.rms_before = out.rms_after = out.largest_torque = Eigen::VectorXd::Zero(n);
  out.residuals.resize(static_cast<Eigen::Index>(holds.size()), n);
  identification::HoldPredictor predicted(chain, out.sensor_rotation, out.sensor_bias);
  for (std::size_t k = 0; k < holds.size(); ++k) {
    const identification::Hold& h = holds[k];
    out.rms_before += (h.tau - predicted(nominal_model.nominal(), h)).cwiseAbs2();
    out.residuals.row(static_cast<Eigen::Index>(k)) = (h.tau - predicted(out.result.theta, h)).transpose();
    out.rms_after += out.residuals.row(static_cast<Eigen::Index>(k)).transpose().cwiseAbs2();
    out.largest_torque = out.largest_torque.cwiseMax(h.tau.cwiseAbs());
  }
  out.rms_before = (out.rms_before / static_cast<double>(holds.size())).cwiseSqrt();
  out.rms_after = (out.rms_after / static_cast<double>(holds.size())).cwiseSqrt();
}

// The friction from the first model's residuals; the masses again from the holds with it taken
// out (a sided hold's torque less side * -f); the friction again from the second model's. From
// here on `holds` are those without friction.
void identifyWithoutFriction(Chain<double, Dynamic>& chain, const identification::Settings& settings, IdentifyOutcome& out,
                             std::vector<identification::Hold>& holds) {
  out.friction = identification::estimateStaticFriction(holds, out.residuals);
  for (identification::Hold& h : holds) h.tau += static_cast<double>(h.side) * out.friction.friction;
  std::vector<std::size_t> all(holds.size());
  for (std::size_t k = 0; k < holds.size(); ++k) all[k] = k;
  out.result = identification::identifyHolds(chain, holds, all, settings, out.sensor_rotation, out.sensor_bias);
  residualsPerJoint(chain, holds, settings, out);
  Eigen::MatrixXd with_friction = out.residuals;  // the torques as measured, against the second model
  for (std::size_t k = 0; k < holds.size(); ++k)
    with_friction.row(static_cast<Eigen::Index>(k)) -= static_cast<double>(holds[k].side) * out.friction.friction.transpose();
  out.friction = identification::estimateStaticFriction(holds, with_friction);
}

// The identified URDF, and whether it reproduces the identification.
void writeModel(const std::string& nominal_xml, const std::string& source, const UrdfOptions& urdf_options, const ChainSpec& spec,
                const std::vector<identification::Hold>& holds, IdentifyOutcome& out) {
  out.written = writeIdentifiedUrdf(nominal_xml, source, urdf_options, spec, out.result.theta, out.result.length_scale, holds,
                                    out.sensor_rotation, out.sensor_bias);
  double scale = 1.0;
  for (const auto& h : holds) scale = std::max(scale, h.tau.cwiseAbs().maxCoeff());
  out.written_ok = out.written.worst_mismatch <= 1e-9 * scale;
}

}  // namespace

IdentifyOutcome identifyFromHolds(const std::string& nominal_xml, const std::string& source, const UrdfOptions& urdf_options,
                                  const std::vector<identification::Hold>& holds, const IdentifyOptions& options) {
  const ChainSpec spec = specFromUrdfString(nominal_xml, urdf_options, source);
  Chain<double, Dynamic> chain(spec);
  IdentifyOutcome out;
  out.joint_names = chain.jointNames();
  out.link_names = chain.linkNames();
  for (int k = 0; k < chain.foldedCount(); ++k) out.folded_joints.push_back(chain.foldedName(k));
  out.offsets_estimated = options.offsets;
  identification::Settings settings;
  settings.offsets = options.offsets;

  findSensor(chain, holds, settings, options, out);
  std::vector<std::size_t> all(holds.size());
  for (std::size_t k = 0; k < holds.size(); ++k) all[k] = k;
  out.result = identification::identifyHolds(chain, holds, all, settings, out.sensor_rotation, out.sensor_bias);
  residualsPerJoint(chain, holds, settings, out);
  std::vector<identification::Hold> without_friction;  // a copy only when friction is asked for
  if (options.friction) {
    without_friction = holds;
    identifyWithoutFriction(chain, settings, out, without_friction);
  }
  const std::vector<identification::Hold>& used = options.friction ? without_friction : holds;
  if (used.size() >= kFewestHoldsToHoldOut) {
    const identification::CrossValidation held_out = identification::crossValidate(chain, used, settings, out.sensor_rotation,
                                                                                   out.sensor_bias, kFolds);
    out.folds = held_out.folds;
    out.held_out_rms = held_out.rms;
    out.held_out_worst = held_out.worst;
  }
  writeModel(nominal_xml, source, urdf_options, spec, used, out);
  return out;
}

}  // namespace gravcomp
