#include "gravcomp/envelope_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "gravcomp/text.hpp"

namespace gravcomp {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v + 0.0);  // + 0.0: no "-0"
  return text;
}

std::string vec(const Eigen::VectorXd& v, const char* format = "%.4g") {
  std::string out = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + fmt(format, v[i]);
  return out + ")";
}

std::string unit(const Chain<double, Dynamic>& chain, int i) { return chain.jointType(i) == JointType::Revolute ? "N m" : "N"; }

std::string jsonNumber(double v) { return std::isfinite(v) ? fmt("%.17g", v) : "null"; }  // fmt drops "-0"

std::string jsonArray(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + jsonNumber(v[i]);
  return out + "]";
}

std::string describeState(const WorstBaseState& s) {
  std::ostringstream t;
  if (s.tilt > 1e-9) {
    t << "base tilted " << fmt("%.2f", s.tilt / kDeg) << " deg about " << vec(s.tilt_axis_B, "%.3f") << " in B";
  } else {
    t << "base level";
  }
  t << ", vertical acceleration " << fmt("%+.3g", s.vertical) << " m/s^2";
  const Eigen::Vector3d& horizontal = s.horizontal_acceleration_B;
  if (horizontal.norm() > 1e-12)
    t << ", horizontal " << fmt("%.3g", horizontal.norm()) << " m/s^2 along " << vec(horizontal.normalized(), "%.3f") << " in B";
  t << "; apparent gravity in B " << vec(s.g_B, "%.4f") << " m/s^2";
  return t.str();
}

std::string outputText(const std::string& title, const std::string& units, const OutputWorstCase& o, bool payload) {
  std::ostringstream t;
  t << title << ": worst " << fmt("%.5g", o.worst) << " " << units << " (level and still: " << fmt("%.5g", o.level) << " " << units;
  if (o.level > 0) t << ", x" << fmt("%.2f", o.worst / o.level);
  t << ")\n    at q = " << vec(o.q) << "; " << describeState(o.state);
  if (payload) t << "; payload " << fmt("%.4g", o.payload_mass) << " kg";
  t << "\n";
  return t.str();
}

std::string outputJson(const std::string& name, const std::string& units, const OutputWorstCase& o, const std::vector<double>& tilts) {
  std::ostringstream j;
  j << "{\"name\": " << jsonString(name) << ", \"worst_torque\": " << jsonNumber(o.worst) << ", \"q\": " << jsonArray(o.q)
    << ", \"gravity_base\": " << jsonArray(o.state.g_B) << ", \"unit\": " << jsonString(units)
    << ", \"signed_torque\": " << jsonNumber(o.signed_value) << ", \"payload_kg\": " << jsonNumber(o.payload_mass)
    << ", \"tilt_deg\": " << jsonNumber(o.state.tilt / kDeg) << ", \"tilt_axis\": " << jsonArray(o.state.tilt_axis_B)
    << ", \"vertical_acceleration\": " << jsonNumber(o.state.vertical)
    << ", \"horizontal_acceleration\": " << jsonArray(o.state.horizontal_acceleration_B)
    << ", \"level_torque\": " << jsonNumber(o.level) << ", \"level_q\": " << jsonArray(o.level_q) << ", \"curve\": [";
  for (std::size_t k = 0; k < o.curve.size() && k < tilts.size(); ++k)
    j << (k ? ", " : "") << "[" << jsonNumber(tilts[k] / kDeg) << ", " << jsonNumber(o.curve[k]) << "]";
  j << "]}";
  return j.str();
}

}  // namespace

std::string envelopeText(const std::string& model, const Chain<double, Dynamic>& chain, const BaseMotionLimits& b,
                         const EnvelopeOptions& options, const Envelope& envelope) {
  std::ostringstream t;
  const bool payload = options.payload_link >= 0 && options.payload_mass_max > 0;
  t << "gravcomp-envelope: " << model << ", " << chain.size() << " joints\n";
  t << "base motion: tilt up to " << fmt("%.3g", b.tilt_max / kDeg) << " deg about any horizontal axis, vertical acceleration "
    << fmt("%.3g", b.vertical_min) << " to " << fmt("%.3g", b.vertical_max) << " m/s^2 (up positive), horizontal up to "
    << fmt("%.3g", b.horizontal_max) << " m/s^2, g = " << fmt("%.4g", b.gravity_magnitude) << " m/s^2\n";
  if (payload)
    t << "payload: 0 to " << fmt("%.4g", options.payload_mass_max) << " kg at " << vec(options.payload_com) << " m in link '"
      << printable(chain.linkNames()[static_cast<std::size_t>(options.payload_link)]) << "'\n";
  t << "static holding only: the base's rotation rates and the arm's own motion are not included\n";
  t << "sweep: " << envelope.swept << " configurations ("
    << (envelope.full_grid ? std::to_string(options.grid) + " per joint, the full grid" : std::string("Halton points; the grid would be larger"))
    << "), then a pattern search from the best " << options.refine_starts << " per joint (" << envelope.refine_evaluations
    << " evaluations); joint ranges from the limits, continuous joints one turn\n";
  for (int i = 0; i < chain.size(); ++i)
    t << outputText("joint " + std::to_string(i + 1) + " " + printable(chain.jointNames()[static_cast<std::size_t>(i)]), unit(chain, i),
                    envelope.joints[static_cast<std::size_t>(i)], payload);
  if (!envelope.motors.empty()) {
    t << "motor space (tau_motor = T^-T tau_joint):\n";
    for (std::size_t m = 0; m < envelope.motors.size(); ++m)
      t << outputText("motor " + std::to_string(m + 1), "N m", envelope.motors[m], payload);
  }
  return t.str();
}

std::string envelopeJson(const Chain<double, Dynamic>& chain, const BaseMotionLimits& b, const EnvelopeOptions& options,
                         const Envelope& envelope) {
  std::ostringstream j;
  j << "{\"joints\": [";
  for (int i = 0; i < chain.size(); ++i)
    j << (i ? ", " : "") << outputJson(chain.jointNames()[static_cast<std::size_t>(i)], unit(chain, i), envelope.joints[static_cast<std::size_t>(i)],
                                       envelope.curve_tilts);
  j << "], \"motors\": [";
  for (std::size_t m = 0; m < envelope.motors.size(); ++m)
    j << (m ? ", " : "") << outputJson("motor " + std::to_string(m + 1), "N m", envelope.motors[m], envelope.curve_tilts);
  j << "], \"bounds\": {\"tilt_max_deg\": " << jsonNumber(b.tilt_max / kDeg) << ", \"vertical_min\": " << jsonNumber(b.vertical_min)
    << ", \"vertical_max\": " << jsonNumber(b.vertical_max) << ", \"horizontal_max\": " << jsonNumber(b.horizontal_max)
    << ", \"gravity\": " << jsonNumber(b.gravity_magnitude) << "}, \"payload\": ";
  if (options.payload_link >= 0)
    j << "{\"link\": " << jsonString(chain.linkNames()[static_cast<std::size_t>(options.payload_link)]) << ", \"kg_max\": "
      << jsonNumber(options.payload_mass_max) << ", \"position_in_link\": " << jsonArray(options.payload_com) << "}";
  else
    j << "null";
  j << ", \"sweep\": {\"configurations\": " << envelope.swept << ", \"full_grid\": " << (envelope.full_grid ? "true" : "false")
    << ", \"grid\": " << options.grid << ", \"refine_starts\": " << options.refine_starts << ", \"refine_evaluations\": "
    << envelope.refine_evaluations << "}, \"static_holding_only\": true}\n";
  return j.str();
}

}  // namespace gravcomp
