#pragma once
// gravcomp-eval --describe: what the loader read from a URDF, as text for a person.

#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/chain_spec.hpp"

namespace gravcomp::eval {

/// The chain base to tip (types, axes, limits, own and carried masses), the links merged into
/// each chain link, the folded joints with their bodies' masses and positions, the tool point
/// and the loader's warnings. `chain` is compiled from `spec` (its folded joints may have moved).
std::string describe(const ChainSpec& spec, const Chain<double, Dynamic>& chain);

}  // namespace gravcomp::eval
