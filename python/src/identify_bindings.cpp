// The holds file and the identification, as gravcomp-identify reads and runs them (the library's
// readHoldsTable, holdsForChain and identifyFromHolds). Needs the URDF loader: the identified
// model is a URDF.

#include <string>
#include <vector>

#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include "arm.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "gravcomp/identification/holds_csv.hpp"
#include "gravcomp/regressor.hpp"
#ifdef GRAVCOMP_PYTHON_HAS_URDF
#include "gravcomp/identify_run.hpp"
#include "gravcomp/identify_summary.hpp"
#include "gravcomp/urdf.hpp"
#endif

namespace gravcomp::python {
namespace {

using identification::HoldsTable;

nb::dict holdsDict(const HoldsTable& table) {
  nb::dict out;
  out["names"] = table.joint_names;
  out["q"] = toArray(table.q);
  out["tau"] = toArray(table.tau);
  out["f"] = toArray(table.f);
  out["folded_names"] = table.extra_q_names;
  out["folded_q"] = toArray(table.extra_q);
  out["source"] = table.source;
  return out;
}

#ifdef GRAVCOMP_PYTHON_HAS_URDF
Eigen::MatrixXd matrixItem(const nb::dict& holds, const char* key, Eigen::Index rows, Eigen::Index cols) {
  if (!holds.contains(key)) fail("identify", std::string("the holds have no \"") + key + "\"");
  const std::string name = std::string("holds[\"") + key + "\"]";
  const MatrixArg m(holds[key], "identify", name.c_str(), rows, cols, false, false);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(m.doubles(), m.rows(), cols);
}

// A holds dict (read_holds' keys) as the table a holds file gives, so that holdsForChain() makes
// the same checks on it as on a file.
HoldsTable tableFromDict(nb::handle object) {
  if (!PyDict_Check(object.ptr())) fail("identify", "holds is a dict with \"names\", \"q\", \"tau\" and \"f\" (what read_holds returns)");
  const nb::dict holds = nb::borrow<nb::dict>(object);
  HoldsTable table;
  if (!holds.contains("names")) fail("identify", "the holds have no \"names\"");
  table.joint_names = nb::cast<std::vector<std::string>>(holds["names"]);
  const auto joints = static_cast<Eigen::Index>(table.joint_names.size());
  table.q = matrixItem(holds, "q", -1, joints);
  const Eigen::Index rows = table.q.rows();
  table.tau = matrixItem(holds, "tau", rows, joints);
  table.f = matrixItem(holds, "f", rows, 3);
  if (holds.contains("folded_names")) table.extra_q_names = nb::cast<std::vector<std::string>>(holds["folded_names"]);
  table.extra_q = table.extra_q_names.empty() ? Eigen::MatrixXd(rows, 0)
                                              : matrixItem(holds, "folded_q", rows, static_cast<Eigen::Index>(table.extra_q_names.size()));
  for (const auto& name : table.joint_names) table.columns.push_back("q_" + name);
  for (const auto& name : table.joint_names) table.columns.push_back("tau_" + name);
  for (const char* axis : {"f_x", "f_y", "f_z"}) table.columns.push_back(axis);
  for (const auto& name : table.extra_q_names) table.columns.push_back("q_" + name);
  for (Eigen::Index k = 0; k < rows; ++k) table.lines.push_back(static_cast<int>(k) + 2);  // as a file's rows, after its header
  table.source = holds.contains("source") ? nb::cast<std::string>(holds["source"]) : std::string("holds");
  return table;
}

std::vector<std::string> texts(const std::vector<identification::Combination>& combinations) {
  std::vector<std::string> out;
  for (const auto& c : combinations) out.push_back(c.text);
  return out;
}

nb::list parameterList(const identification::Result& result) {
  const nb::object make_dict = nb::module_::import_("builtins").attr("dict");
  nb::list out;
  for (const auto& p : result.parameters)
    out.append(make_dict(nb::arg("name") = p.name, nb::arg("nominal") = p.nominal, nb::arg("value") = p.value,
                         nb::arg("sigma") = p.sigma, nb::arg("determined") = p.determined));
  return out;
}

nb::dict outcomeDict(const IdentifyOutcome& outcome, int joints) {
  const identification::Result& r = outcome.result;
  nb::dict out;
  out["rank"] = r.rank;
  out["rank_level"] = r.rank_level;
  out["parameter_count"] = r.parameter_count;
  out["holds"] = r.holds;
  out["tilted_holds"] = r.tilted_holds;
  out["condition"] = r.condition;
  out["condition_level"] = r.condition_level;
  out["theta"] = toArray(Eigen::VectorXd(r.theta.head(kParametersPerLink * joints)));
  Eigen::VectorXd sigma(static_cast<Eigen::Index>(r.parameters.size()));
  for (std::size_t k = 0; k < r.parameters.size(); ++k) sigma[static_cast<Eigen::Index>(k)] = r.parameters[k].sigma;
  out["sigma"] = toArray(Eigen::VectorXd(sigma.head(kParametersPerLink * joints)));
  out["offsets"] = outcome.offsets_estimated ? nb::cast(toArray(Eigen::VectorXd(r.theta.segment(kParametersPerLink * joints, joints))))
                                             : nb::none();
  out["offset_sigma"] = outcome.offsets_estimated ? nb::cast(toArray(Eigen::VectorXd(sigma.tail(joints)))) : nb::none();
  out["parameters"] = parameterList(r);
  out["residual_rms"] = toArray(outcome.rms_after);
  out["residual_rms_nominal"] = toArray(outcome.rms_before);
  out["largest_torque"] = toArray(outcome.largest_torque);
  out["held_out_rms"] = outcome.folds > 0 ? nb::cast(toArray(outcome.held_out_rms)) : nb::none();
  out["held_out_worst"] = outcome.held_out_worst;
  out["folds"] = outcome.folds;
  out["sensor_rpy"] = toArray(Eigen::VectorXd(outcome.sensor_rpy));
  out["sensor_bias"] = toArray(Eigen::VectorXd(outcome.sensor_bias));
  out["kept_nominal"] = texts(r.kept_nominal);
  out["tilt_only"] = texts(r.tilt_only);
  std::vector<std::string> fixes;
  for (const auto& fix : r.fixes) fixes.push_back(physicalFixText(fix, outcome.link_names));
  out["fixes"] = fixes;
  out["warnings"] = outcome.written.warnings;
  out["xml"] = outcome.written.xml;
  out["summary"] = identifySummary(outcome);
  return out;
}

nb::dict identifyOf(const Arm& arm, nb::handle holds_in, nb::handle rpy, bool estimate_mounting, bool estimate_bias, bool offsets) {
  if (arm.urdf().xml.empty())
    fail("identify", "this arm was not loaded from a URDF, and the identified model is one (load_urdf() the robot's URDF, e.g. "
                     "urdf/raven_left.urdf for the RAVEN II)");
  std::vector<HoldsTable> tables;
  if (PyList_Check(holds_in.ptr()) || PyTuple_Check(holds_in.ptr())) {
    for (nb::handle item : nb::borrow<nb::sequence>(holds_in)) tables.push_back(tableFromDict(item));
  } else {
    tables.push_back(tableFromDict(holds_in));
  }
  IdentifyOptions options;
  options.sensor_rpy = VectorArg(rpy, "identify", "sensor_rpy", 3).vector3();
  options.estimate_mounting = estimate_mounting;
  options.estimate_bias = estimate_bias;
  options.offsets = offsets;
  UrdfOptions urdf_options;
  urdf_options.tip = arm.urdf().tip;
  urdf_options.base = arm.urdf().base;
  urdf_options.strict = arm.urdf().strict;
  const Chain<double, Dynamic> chain = arm.snapshot();
  IdentifyOutcome outcome;
  {
    nb::gil_scoped_release unlocked;
    std::vector<identification::Hold> holds;
    for (const HoldsTable& table : tables) {
      const auto more = identification::holdsForChain(table, chain);
      holds.insert(holds.end(), more.begin(), more.end());
    }
    outcome = identifyFromHolds(arm.urdf().xml, arm.source(), urdf_options, holds, options);
  }
  if (!outcome.written_ok)
    throw gravcomp::Error("identify: the identified URDF does not reproduce the identification (a bug: please report it)");
  return outcomeDict(outcome, arm.size());
}
#endif

}  // namespace

void bindIdentification(nb::module_& m) {
  nb::exception<identification::HoldsError>(m, "HoldsError", m.attr("Error").ptr());
  m.def("read_holds", [](const std::string& path) { return holdsDict(identification::readHoldsTable(path)); }, nb::arg("path"),
        "A holds CSV (gravcomp-identify's): {\"names\", \"q\" (K, n), \"tau\" (K, n), \"f\" (K, 3), \"folded_names\", \"folded_q\", \"source\"}");
  m.def("_read_holds_text", [](const std::string& text, const std::string& source) {
        return holdsDict(identification::readHoldsTableText(text, source));
      }, nb::arg("text"), nb::arg("source"));
#ifdef GRAVCOMP_PYTHON_HAS_URDF
  m.def("_identify", &identifyOf, nb::arg("arm"), nb::arg("holds"), nb::arg("sensor_rpy").none(), nb::arg("estimate_mounting"),
        nb::arg("estimate_bias"), nb::arg("offsets"));
  m.def("_arm_from_urdf_text", &armFromUrdfText, nb::arg("xml"), nb::arg("source"), nb::arg("tip"), nb::arg("base"), nb::arg("strict"));
#else
  m.def("_identify", [](nb::args, nb::kwargs) -> nb::object {
    throw nb::value_error("identify: this build of gravcomp has no URDF loader (urdfdom was not found when it was built: "
                          "install liburdfdom-dev and reinstall); the identified model is a URDF");
  });
#endif
}

}  // namespace gravcomp::python
