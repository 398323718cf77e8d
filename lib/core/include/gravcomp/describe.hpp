#pragma once
// What a chain was built from, as text for a person: the text gravcomp-eval --describe prints.

#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/chain_spec.hpp"

namespace gravcomp {

/// The chain base to tip (types, axes, limits, own and carried masses), the links merged into
/// each chain link, the folded joints with their bodies' masses and positions, the tool point
/// and the loader's warnings. `chain` is compiled from `spec` (its folded joints may have moved).
/// Names are printable() (one line, valid UTF-8). Throws only what allocation throws.
std::string describeChain(const ChainSpec& spec, const Chain<double, Dynamic>& chain);

}  // namespace gravcomp
