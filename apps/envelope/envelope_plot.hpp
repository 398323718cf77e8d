#pragma once
// gravcomp-envelope's figure: each output's worst case against the tilt limit, drawn by matplotlib.
#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/envelope.hpp"

namespace gravcomp::envelope {

/// Writes `png`; false when matplotlib did not run (or its temporary JSON could not be written).
bool plot(const Chain<double, Dynamic>& chain, const Envelope& envelope, const std::string& png);

}  // namespace gravcomp::envelope
