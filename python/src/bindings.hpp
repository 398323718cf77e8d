#pragma once
// The module's parts, one file each; module.cpp calls the bind*() functions.

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

namespace gravcomp::python {

namespace nb = nanobind;
class Arm;

void bindErrors(nb::module_& m);
void bindArm(nb::module_& m);
void bindAnalysis(nb::module_& m);

/// Arm.compensation_batch and Arm.regressor_batch (batch_bindings.cpp).
nb::object compensationBatchOf(const Arm& arm, nb::handle q, nb::handle g);
nb::object regressorBatchOf(const Arm& arm, nb::handle q, nb::handle g);

}  // namespace gravcomp::python
