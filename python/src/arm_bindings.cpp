// gravcomp.Arm and the functions that make one (load_urdf, raven) or feed one (apparent_gravity).
// Every number comes from the library's own calls; this file only checks, converts and locks.

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arm.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "gravcomp/batch.hpp"
#include "gravcomp/compensation.hpp"
#include "gravcomp/describe.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/regressor.hpp"
#include "gravcomp/rotating_base.hpp"
#include "gravcomp/sensor.hpp"
#include "gravcomp/text.hpp"
#ifdef GRAVCOMP_PYTHON_HAS_URDF
#include "gravcomp/urdf.hpp"
#endif

namespace gravcomp::python {
namespace {

using Vector = nb::object;  // a numpy array

// Each thread's workspace for the single calls: no allocation per call once it has the size.
Workspace<double, Dynamic>& threadWorkspace(int joints) {
  thread_local Workspace<double, Dynamic> workspace;
  if (workspace.size() != joints) workspace.resize(joints);
  return workspace;
}

void check(Status status, const char* where) {
  if (status != Status::Ok) fail(where, toString(status));
}

std::string names(const std::vector<std::string>& list) {
  std::string out;
  for (std::size_t k = 0; k < list.size() && k < 20; ++k) out += (k ? ", " : "") + printable(list[k]);
  if (list.size() > 20) out += ", ...";
  return out.empty() ? "none" : out;
}

void setFolded(Arm& arm, const std::string& name, double value, const char* where) {
  const int index = arm.chain().foldedIndex(name);
  if (index < 0) {
    std::vector<std::string> known;
    for (int k = 0; k < arm.chain().foldedCount(); ++k) known.push_back(arm.chain().foldedName(k));
    fail(where, "'" + printable(name) + "' is not a movable joint off the chain (folded joints: " + names(known) + ")");
  }
  if (arm.chain().foldedIsMimic(index)) fail(where, "'" + printable(name) + "' is a mimic joint; set its master instead");
  if (!std::isfinite(value)) fail(where, "the value for '" + printable(name) + "' is not finite (non-finite input)");
  Status status;
  {
    nb::gil_scoped_release unlocked;  // waiting for running batches to finish must not stall other threads
    status = arm.setFoldedJoint(index, value);
  }
  check(status, where);
}

int linkArgument(const Arm& arm, nb::handle link, const char* where) {
  if (PyLong_Check(link.ptr())) {
    const long index = PyLong_AsLong(link.ptr());
    if (index < 0 || index >= arm.size())
      fail(where, "link index " + std::to_string(index) + " is outside 0.." + std::to_string(arm.size() - 1) + " (bad index)");
    return static_cast<int>(index);
  }
  if (!PyUnicode_Check(link.ptr())) fail(where, "link must be a link name or an index");
  const std::string name = nb::cast<std::string>(link);
  const int index = arm.linkIndex(name);
  if (index < 0) fail(where, "'" + printable(name) + "' is not a link of the chain (links: " + names(arm.chain().linkNames()) + ")");
  return index;
}

// The calls of (q, g_B): the compensation G (n,) and its regressor Y (n, 4n).
template <bool Regressor>
Vector gravityCallOf(const Arm& arm, nb::handle q_in, nb::handle g_in) {
  const char* where = Regressor ? "gravity_regressor" : "compensation";
  const int n = arm.size();
  const VectorArg q(q_in, where, "q", n);
  const VectorArg g(g_in, where, "g_B", 3);
  const auto joints = static_cast<std::size_t>(n);
  double* out = nullptr;
  Vector result = Regressor ? newArray<double>({joints, kParametersPerLink * joints}, &out) : newArray<double>({joints}, &out);
  const auto lock = arm.readLock();
  Workspace<double, Dynamic>& ws = threadWorkspace(n);
  Status status;
  if constexpr (Regressor) {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> y(out, n, kParametersPerLink * n);
    status = gravityRegressor(arm.chain(), ws, q.map(), g.vector3(), y);
  } else {
    Eigen::Map<Eigen::VectorXd> tau(out, n);
    status = compensation(arm.chain(), ws, q.map(), g.vector3(), tau);
  }
  check(status, where);
  return result;
}

Vector exactCompensationOf(const Arm& arm, nb::handle q_in, nb::handle f_in, nb::handle s_in, nb::handle w_in, nb::handle a_in) {
  const char* where = "exact_compensation";
  const int n = arm.size();
  const VectorArg q(q_in, where, "q", n);
  BaseSensorReadings<double> base;
  base.specific_force = VectorArg(f_in, where, "specific_force", 3).vector3();
  base.sensor_position = VectorArg(s_in, where, "sensor_position", 3).vector3();
  base.angular_velocity = VectorArg(w_in, where, "angular_velocity", 3).vector3();
  base.angular_acceleration = VectorArg(a_in, where, "angular_acceleration", 3).vector3();
  double* out = nullptr;
  Vector tau = newArray<double>({static_cast<std::size_t>(n)}, &out);
  const auto lock = arm.readLock();
  Eigen::Map<Eigen::VectorXd> tau_map(out, n);
  check(exactCompensation(arm.chain(), threadWorkspace(n), q.map(), base, tau_map), where);
  return tau;
}

Vector toolPoseOf(const Arm& arm, nb::handle q_in) {
  const int n = arm.size();
  const VectorArg q(q_in, "tool_pose", "q", n);
  double* out = nullptr;
  Vector pose = newArray<double>({4, 4}, &out);
  const auto lock = arm.readLock();
  Workspace<double, Dynamic>& ws = threadWorkspace(n);
  check(forwardKinematics(arm.chain(), ws, q.map()), "tool_pose");
  Eigen::Matrix4d x_BT = linkPose(arm.chain(), ws, n - 1).matrix();
  x_BT.block<3, 1>(0, 3) = toolPosition(arm.chain(), ws);
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> pose_map(out);
  pose_map = x_BT;
  return pose;
}

Vector toolJacobianOf(const Arm& arm, nb::handle q_in) {
  const int n = arm.size();
  const VectorArg q(q_in, "tool_jacobian", "q", n);
  const auto lock = arm.readLock();
  Workspace<double, Dynamic>& ws = threadWorkspace(n);
  check(forwardKinematics(arm.chain(), ws, q.map()), "tool_jacobian");
  Chain<double, Dynamic>::Jacobian jacobian(6, n);
  check(toolJacobian(arm.chain(), ws, jacobian), "tool_jacobian");
  return toArray(Eigen::MatrixXd(jacobian));
}

nb::object foldedJoints(const Arm& arm) {
  nb::dict out;
  const auto lock = arm.readLock();
  for (int k = 0; k < arm.chain().foldedCount(); ++k) out[arm.chain().foldedName(k).c_str()] = arm.chain().foldedValue(k);
  return out;
}

std::vector<std::string> jointTypes(const Arm& arm) {
  std::vector<std::string> out;
  for (int i = 0; i < arm.size(); ++i) out.push_back(arm.chain().jointType(i) == JointType::Revolute ? "revolute" : "prismatic");
  return out;
}

std::unique_ptr<Arm> ravenArm(const std::string& side) {
  if (side != "left" && side != "right") fail("raven", "the arm is \"left\" or \"right\", not '" + printable(side) + "'");
  const raven::Arm arm = side == "left" ? raven::Arm::Left : raven::Arm::Right;
  return std::make_unique<Arm>(raven::spec(arm), Arm::UrdfReading{}, "RAVEN II " + side + " arm",
                               raven::motorTransmission().inverse().transpose());
}

#ifdef GRAVCOMP_PYTHON_HAS_URDF
std::unique_ptr<Arm> loadUrdfArm(const std::string& path, std::optional<std::string> tip, std::optional<std::string> base,
                                 std::optional<std::map<std::string, double>> folded, bool strict) {
  auto arm = armFromUrdfText(readUrdfText(path), path, tip.value_or(""), base.value_or(""), strict);
  if (folded)
    for (const auto& [name, value] : *folded) setFolded(*arm, name, value, "load_urdf: folded");
  return arm;
}
#endif

}  // namespace

#ifdef GRAVCOMP_PYTHON_HAS_URDF
std::unique_ptr<Arm> armFromUrdfText(std::string xml, const std::string& source, const std::string& tip, const std::string& base,
                                     bool strict) {
  UrdfOptions options;
  options.tip = tip;
  options.base = base;
  options.strict = strict;
  ChainSpec spec = specFromUrdfString(xml, options, source);
  return std::make_unique<Arm>(std::move(spec), Arm::UrdfReading{std::move(xml), tip, base, strict}, source, Eigen::MatrixXd());
}
#endif

Vector apparentGravityOf(nb::handle f_in, nb::handle r_in) {
  const char* where = "apparent_gravity";
  const Eigen::Vector3d f = VectorArg(f_in, where, "specific_force", 3).vector3();
  Eigen::Matrix3d r_BS = Eigen::Matrix3d::Identity();
  if (!r_in.is_none()) {
    const MatrixArg r(r_in, where, "R_BS", 3, 3, false, false);
    r_BS = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.doubles());
    const double error = (r_BS.transpose() * r_BS - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (error > 1e-6 || r_BS.determinant() < 0.0)
      fail(where, "R_BS is not a rotation (R^T R differs from I by " + std::to_string(error) + ", or det R < 0)");
  }
  return toArray(Eigen::VectorXd(apparentGravity(f, r_BS)));
}

void bindArm(nb::module_& m) {
  nb::class_<Arm>(m, "Arm", nb::is_weak_referenceable(), "A serial chain: compensation, regressor, kinematics. Thread-safe; see the README's \"From Python\".")
      .def_prop_ro("num_joints", &Arm::size)
      .def_prop_ro("joint_names", [](const Arm& a) { return a.chain().jointNames(); })
      .def_prop_ro("link_names", [](const Arm& a) { return a.chain().linkNames(); })
      .def_prop_ro("base_name", [](const Arm& a) { return a.chain().baseName(); })
      .def_prop_ro("joint_types", &jointTypes)
      .def_prop_ro("lower", [](const Arm& a) { return toArray(Eigen::VectorXd(a.chain().lowerLimits())); }, nb::rv_policy::automatic)
      .def_prop_ro("upper", [](const Arm& a) { return toArray(Eigen::VectorXd(a.chain().upperLimits())); }, nb::rv_policy::automatic)
      .def_prop_ro("effort", [](const Arm& a) { return toArray(Eigen::VectorXd(a.chain().effortLimits())); }, nb::rv_policy::automatic)
      .def_prop_ro("velocity_limit", [](const Arm& a) { return toArray(Eigen::VectorXd(a.chain().velocityLimits())); }, nb::rv_policy::automatic)
      .def_prop_ro("warnings", [](const Arm& a) { return a.spec().warnings; })
      .def_prop_ro("source", &Arm::source)
      .def("_urdf_reading", [](const Arm& a) { return nb::make_tuple(a.urdf().tip, a.urdf().base, a.urdf().strict); })
      .def_prop_ro("folded_joints", &foldedJoints, "{name: position} of the movable joints off the chain")
      .def_prop_ro("motor_map", [](const Arm& a) -> nb::object {
        if (a.motorMap().size() == 0) return nb::none();
        return toArray(a.motorMap());
      }, nb::rv_policy::automatic, "motor torques = motor_map @ joint torques (a built-in model's transmission), or None")
      .def("set_payload", [](Arm& a, nb::handle link, double mass, nb::handle com) {
        const int index = linkArgument(a, link, "set_payload");
        const Eigen::Vector3d c = VectorArg(com, "set_payload", "com", 3).vector3();
        if (!std::isfinite(mass) || mass < 0.0) fail("set_payload", "the mass must be finite and 0 or more (bad value)");
        Status status;
        {
          nb::gil_scoped_release unlocked;  // waiting for running batches to finish must not stall other threads
          status = a.setPayload(index, mass, c);
        }
        check(status, "set_payload");
      }, nb::arg("link"), nb::arg("mass"), nb::arg("com").none() = nb::make_tuple(0.0, 0.0, 0.0),
         "A point payload on a link (name or index): mass (kg), centre of mass in the link's own frame (m). 0 kg removes it.")
      .def("payload", [](const Arm& a, nb::handle link) {
        const int index = linkArgument(a, link, "payload");
        const auto lock = a.readLock();
        const Eigen::Vector3d com = a.chain().linkRotation(index).transpose() * a.chain().payloadCom(index);
        return nb::make_tuple(a.chain().payloadMass(index), toArray(Eigen::VectorXd(com)));
      }, nb::arg("link"), "(mass, com in the link's own frame) of a link's payload")
      .def("set_folded_joint", [](Arm& a, const std::string& name, double value) { setFolded(a, name, value, "set_folded_joint"); },
           nb::arg("name"), nb::arg("value"))
      .def("describe", [](const Arm& a) {
        const auto lock = a.readLock();
        return describeChain(a.spec(), a.chain());
      }, "What the model holds, as gravcomp-eval --describe prints it")
      .def("compensation", &gravityCallOf<false>, nb::arg("q").none(), nb::arg("g_B").none(),
           "G(q, g_B): the joint torques (N m, N) that hold q against the apparent gravity g_B (m/s^2, base frame)")
      .def("exact_compensation", &exactCompensationOf, nb::arg("q").none(), nb::arg("specific_force").none(),
           nb::arg("sensor_position").none() = nb::make_tuple(0.0, 0.0, 0.0), nb::arg("angular_velocity").none() = nb::make_tuple(0.0, 0.0, 0.0),
           nb::arg("angular_acceleration").none() = nb::make_tuple(0.0, 0.0, 0.0),
           "The hold torques on a rotating base, the arm still; every vector in the base frame")
      .def("gravity_regressor", &gravityCallOf<true>, nb::arg("q").none(), nb::arg("g_B").none(), "Y(q, g_B), (n, 4n): Y @ mass_parameters() == compensation")
      .def("mass_parameters", [](const Arm& a) {
        const auto lock = a.readLock();
        return toArray(Eigen::VectorXd(massParameters(a.chain())));
      }, "(m_j, m_j c_j) per link in its own frame, payloads and folded bodies included: (4n,)")
      .def("tool_pose", &toolPoseOf, nb::arg("q").none(), "X_BT, (4, 4): the tool frame in the base frame")
      .def("tool_jacobian", &toolJacobianOf, nb::arg("q").none(), "(6, n): linear rows, then angular, in the base frame")
      .def("compensation_batch", &compensationBatchOf, nb::arg("Q").none(), nb::arg("G").none(),
           "G(q, g) for K rows at once: Q (K, n), G (K, 3) or (3,); float32 in, float32 out. Releases the GIL.")
      .def("regressor_batch", &regressorBatchOf, nb::arg("Q").none(), nb::arg("G").none(), "(K, n, 4n): the regressor of each row. Releases the GIL.")
      .def("__repr__", [](const Arm& a) {
        return "<gravcomp.Arm " + printable(a.source()) + ": " + std::to_string(a.size()) + " joints, base '" + printable(a.chain().baseName()) + "'>";
      });

  m.def("raven", &ravenArm, nb::arg("arm") = "left", "A RAVEN II positioning arm, \"left\" or \"right\" (the thesis's tables)");
#ifdef GRAVCOMP_PYTHON_HAS_URDF
  m.def("load_urdf", &loadUrdfArm, nb::arg("path"), nb::arg("tip").none() = nb::none(), nb::arg("base").none() = nb::none(),
        nb::arg("folded").none() = nb::none(), nb::arg("strict") = false, "A chain from a URDF file, as gravcomp-eval reads it");
#else
  m.def("load_urdf", [](nb::args, nb::kwargs) -> nb::object {
    throw nb::value_error("load_urdf: this build of gravcomp has no URDF loader (urdfdom was not found when it was built: "
                          "install liburdfdom-dev and reinstall)");
  });
#endif
  m.def("apparent_gravity", &apparentGravityOf, nb::arg("specific_force").none(), nb::arg("R_BS").none() = nb::none(),
        "g_B = R_BS @ (-f): the apparent gravity in the base frame from an accelerometer's specific force");
}

}  // namespace gravcomp::python
