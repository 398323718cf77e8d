#pragma once
// An identification's outcome (identify_run.hpp) as text for a person: what gravcomp-identify
// prints on stdout, but for the lines naming the files it wrote.

#include <string>
#include <vector>

#include "gravcomp/identification/result.hpp"
#include "gravcomp/identify_run.hpp"

namespace gravcomp {

/// What was done to keep a link's mass physical, and why, in one line; `link_names` are the
/// chain's (fix.link indexes them). Throws std::out_of_range for a link beyond them.
std::string physicalFixText(const identification::PhysicalFix& fix, const std::vector<std::string>& link_names);

/// The holds, rank and condition number; per joint the largest torque and the residual RMS
/// (nominal, identified, held out); each parameter; the combinations only the tilted holds fix
/// and those kept nominal; the physical fixes; the written model's warnings; the offsets (with
/// IdentifyOptions::offsets); the mounting and bias (when estimated). Lines end in '\n'. Throws
/// only what allocation throws.
std::string identifySummary(const IdentifyOutcome& outcome);

}  // namespace gravcomp
