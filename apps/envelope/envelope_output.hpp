#pragma once
// gravcomp-envelope's outputs: the printed table, the JSON file and the figure.
#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/envelope.hpp"

namespace gravcomp::envelope {

std::string textReport(const std::string& model, const Chain<double, Dynamic>& chain, const BaseMotionLimits& bounds,
                       const EnvelopeOptions& options, const Envelope& envelope);
std::string jsonReport(const Chain<double, Dynamic>& chain, const BaseMotionLimits& bounds, const EnvelopeOptions& options,
                       const Envelope& envelope);
/// Each output's worst case against the tilt limit; false when matplotlib did not run.
bool plot(const Chain<double, Dynamic>& chain, const Envelope& envelope, const std::string& png);

}  // namespace gravcomp::envelope
