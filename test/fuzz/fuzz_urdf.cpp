// Fuzz target: the URDF loader on any bytes. Refusals are gravcomp::Error; a chain it accepts
// builds, and its compensation at q = 0 is finite or says why not.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const gravcomp::ChainSpec spec = gravcomp::specFromUrdfString(xml, {}, "fuzz");
    const gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
    gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
    Eigen::VectorXd tau(chain.size());
    const gravcomp::Status status = gravcomp::compensation(chain, workspace, Eigen::VectorXd::Zero(chain.size()), gravcomp::levelGravity(), tau);
    if (status == gravcomp::Status::Ok && !tau.allFinite()) std::abort();  // Ok must mean finite
  } catch (const gravcomp::Error&) {
  }
  return 0;
}
