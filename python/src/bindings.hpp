#pragma once
// The module's parts, one file each; module.cpp calls the bind*() functions.

#include <memory>
#include <string>

#include <nanobind/nanobind.h>

namespace gravcomp::python {

namespace nb = nanobind;
class Arm;

void bindErrors(nb::module_& m);
void bindArm(nb::module_& m);
void bindAnalysis(nb::module_& m);
void bindIdentification(nb::module_& m);  // identify_bindings.cpp: needs the URDF loader
void bindBenchSupport(nb::module_& m);    // bench_bindings.cpp: C++ timings for bench/python_bench.py
void bindLogs(nb::module_& m);            // log_bindings.cpp: needs LCM

/// An arm from URDF text (arm_bindings.cpp; with the URDF loader only).
std::unique_ptr<Arm> armFromUrdfText(std::string xml, const std::string& source, const std::string& tip, const std::string& base,
                                     bool strict);

/// Arm.compensation_batch and Arm.regressor_batch (batch_bindings.cpp).
nb::object compensationBatchOf(const Arm& arm, nb::handle q, nb::handle g);
nb::object regressorBatchOf(const Arm& arm, nb::handle q, nb::handle g);

}  // namespace gravcomp::python
