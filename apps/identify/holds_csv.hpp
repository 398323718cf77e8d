#pragma once
// The holds file of gravcomp-identify and gravcomp-log holds: CSV, one header row, one row per
// static hold. Columns q_<joint> and tau_<joint> for every chain joint, f_x, f_y, f_z (the
// accelerometer's specific force, sensor frame, m/s^2), optionally q_<folded joint>; other
// columns are ignored.

#include <string>
#include <vector>

#include "gravcomp/chain.hpp"
#include "gravcomp/identification/mounting.hpp"

namespace gravcomp::identify {

/// A holds file that cannot be used; the message is one line naming the file (and line).
class HoldsError : public gravcomp::Error {
 public:
  using gravcomp::Error::Error;
};

/// Reads every row of `path`. Throws HoldsError for a missing or unknown joint column, a
/// duplicate column, a row of the wrong width, a value that is not a finite number, or a file
/// without a row.
std::vector<identification::Hold> readHolds(const std::string& path, const Chain<double, Dynamic>& chain);

}  // namespace gravcomp::identify
