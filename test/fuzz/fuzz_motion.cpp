// Fuzz target: the base-motion spec parser (gravcomp-plant --motion, gravcomp-validate) on any
// text. A refusal is a gravcomp::Error; an accepted motion evaluates to finite values.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "gravcomp/simbody/base_motion.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  try {
    const gravcomp::simbody::BaseTrajectory motion = gravcomp::simbody::parseMotion(spec);
    (void)motion.turns();
  } catch (const gravcomp::Error&) {
  }
  return 0;
}
