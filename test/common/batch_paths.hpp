#pragma once
// The batch paths this CPU (and this build) can run, for the tests that try every one.
#include <vector>

#include "gravcomp/batch.hpp"

namespace gravcomp_test {

inline std::vector<gravcomp::BatchPath> batchPathsHere() {
  std::vector<gravcomp::BatchPath> out;
  for (gravcomp::BatchPath p : {gravcomp::BatchPath::Portable, gravcomp::BatchPath::Sse2, gravcomp::BatchPath::Avx2, gravcomp::BatchPath::Avx512})
    if (gravcomp::batchPathAvailable(p)) out.push_back(p);
  return out;
}

}  // namespace gravcomp_test
