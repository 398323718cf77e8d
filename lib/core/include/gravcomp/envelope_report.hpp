#pragma once
// An envelope (gravcomp/envelope.hpp) as text for a person and as JSON for scripts: what
// gravcomp-envelope prints and writes with --json. Eigen and the standard library only.

#include <string>

#include "gravcomp/chain.hpp"
#include "gravcomp/envelope.hpp"

namespace gravcomp {

/// The printed table: the bounds and payload searched, the sweep, and each joint's (then each
/// motor's) worst case with its configuration and base state, beside the level-and-still value.
/// `model` names the robot in the first line; `options` and `bounds` are those actuatorEnvelope()
/// was given. Joint and link names are printable(). Throws only what allocation throws.
std::string envelopeText(const std::string& model, const Chain<double, Dynamic>& chain, const BaseMotionLimits& bounds,
                         const EnvelopeOptions& options, const Envelope& envelope);

/// The same numbers as one JSON object on one line, ending in a newline: "joints" and "motors"
/// (each with its curve of worst cases against the tilt limit, in degrees), "bounds", "payload"
/// (null without one), "sweep". Non-finite numbers are null; names are jsonString(). Throws only
/// what allocation throws.
std::string envelopeJson(const Chain<double, Dynamic>& chain, const BaseMotionLimits& bounds, const EnvelopeOptions& options,
                         const Envelope& envelope);

}  // namespace gravcomp
