// The analyses a CLI also runs: the actuator envelope (gravcomp-envelope), the holds file and the
// identification (gravcomp-identify). Each returns what the CLI writes, from the same library
// calls, so the digits agree; python/gravcomp/__init__.py turns it into Python objects.

#include <cmath>
#include <string>

#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>

#include "arm.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "gravcomp/envelope.hpp"
#include "gravcomp/envelope_report.hpp"
#include "gravcomp/text.hpp"

namespace gravcomp::python {
namespace {

constexpr double kDegree = M_PI / 180.0;

BaseMotionLimits motionLimits(double tilt_max_deg, nb::handle vertical, double horizontal) {
  const char* where = "envelope";
  if (!(tilt_max_deg >= 0.0 && tilt_max_deg <= 90.0)) fail(where, "tilt_max_deg must be 0 to 90 degrees, got " + std::to_string(tilt_max_deg));
  BaseMotionLimits limits;
  limits.tilt_max = tilt_max_deg * kDegree;
  const VectorArg v(vertical, where, "accel_vertical", 2);
  if (v.map()[0] > v.map()[1]) fail(where, "accel_vertical is (min, max) with min <= max");
  limits.vertical_min = v.map()[0];
  limits.vertical_max = v.map()[1];
  if (!(horizontal >= 0.0) || !std::isfinite(horizontal)) fail(where, "accel_horizontal is a magnitude: finite, 0 or more");
  limits.horizontal_max = horizontal;
  if (const std::string problem = checkBounds(limits); !problem.empty()) fail(where, problem);
  return limits;
}

// payload: None, or (link, kg_max) with link a link name, an index or "tool" (the tool point).
void payloadOption(const Arm& arm, nb::handle payload, EnvelopeOptions& options) {
  if (payload.is_none()) return;
  const char* where = "envelope";
  if (!PyTuple_Check(payload.ptr()) && !PyList_Check(payload.ptr())) fail(where, "payload is (link, kg_max)");
  nb::sequence pair = nb::borrow<nb::sequence>(payload);
  if (nb::len(pair) != 2) fail(where, "payload is (link, kg_max)");
  const double mass = nb::cast<double>(pair[0 + 1]);
  if (!(mass >= 0.0 && mass <= 1e6)) fail(where, "payload: the mass must be 0 to 1e6 kg");
  nb::object link = pair[0];
  options.payload_mass_max = mass;
  if (PyUnicode_Check(link.ptr()) && nb::cast<std::string>(link) == "tool") {
    options.payload_link = arm.size() - 1;
    options.payload_com = arm.spec().tool_point;
    return;
  }
  if (PyLong_Check(link.ptr())) {
    const long index = PyLong_AsLong(link.ptr());
    if (index < 0 || index >= arm.size()) fail(where, "payload: link index outside the chain (bad index)");
    options.payload_link = static_cast<int>(index);
    return;
  }
  const int index = PyUnicode_Check(link.ptr()) ? arm.linkIndex(nb::cast<std::string>(link)) : -1;
  if (index < 0) fail(where, "payload: not a link of the chain (a link name, an index or \"tool\")");
  options.payload_link = index;
}

// (the JSON gravcomp-envelope --json writes, the table it prints)
std::tuple<std::string, std::string> envelopeOf(const Arm& arm, double tilt_max_deg, nb::handle vertical, double horizontal,
                                                nb::handle payload, int grid) {
  const BaseMotionLimits limits = motionLimits(tilt_max_deg, vertical, horizontal);
  if (grid < 2 || grid > 10000) fail("envelope", "grid is a whole number of points per joint, 2 to 10000");
  EnvelopeOptions options;
  options.grid = grid;
  payloadOption(arm, payload, options);
  options.motor_map = arm.motorMap();
  const Chain<double, Dynamic> chain = arm.snapshot();
  Envelope envelope;
  {
    nb::gil_scoped_release unlocked;
    envelope = actuatorEnvelope(chain, limits, options);
  }
  return {envelopeJson(chain, limits, options, envelope), envelopeText(printable(arm.source()), chain, limits, options, envelope)};
}

}  // namespace

void bindAnalysis(nb::module_& m) {
  m.def("_envelope", &envelopeOf, nb::arg("arm"), nb::arg("tilt_max_deg"), nb::arg("accel_vertical"), nb::arg("accel_horizontal"),
        nb::arg("payload").none(), nb::arg("grid"));
}

}  // namespace gravcomp::python
