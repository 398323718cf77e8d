#pragma once
// Runs a matplotlib script for an app's figure: Debian's python3 first (its matplotlib is the one
// scripts/setup.sh installs), then whichever python3 is on PATH; no shell; the script's output
// is discarded.
#include <string>
#include <vector>

namespace gravcomp::cli {

/// True when `python3 -c script args...` exited 0.
bool runPythonScript(const char* script, const std::vector<std::string>& args);

}  // namespace gravcomp::cli
