#pragma once
// Each joint's static friction from holds taken in pairs: one pose approached from below and
// once from above (the controller's --target identify). Friction holds against the motion that
// ended each hold, so the two torques differ by twice it while gravity, the same at one pose,
// cancels: f = (tau_from_below - tau_from_above) / 2, averaged over the pairs.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/identification/holds_csv.hpp"

namespace gravcomp::identification {

struct StaticFriction {
  Eigen::VectorXd friction;  ///< per joint, N m or N: the mean over the pairs
  Eigen::VectorXd sigma;     ///< per joint: the pairs' standard deviation (NaN with a single pair)
  int pairs = 0;             ///< pairs with both sides
};

/// The pairs of every table (a pair belongs to its file), in the order of `joint_names` (each
/// table must have them all). Throws HoldsError for a table without pair and side columns, a
/// joint it lacks, or no complete pair in any.
StaticFriction estimateStaticFriction(const std::vector<HoldsTable>& tables, const std::vector<std::string>& joint_names);

/// The same, from each hold's residual against a model (its torque minus what the model predicts
/// there; every table's rows in turn, columns in the order of `joint_names`), so that gravity
/// cancels even where a pair's two holds differ in it: the base tilted between them, or stiction
/// left them apart. Throws HoldsError as above, and for residuals of another size.
StaticFriction estimateStaticFriction(const std::vector<HoldsTable>& tables, const std::vector<std::string>& joint_names,
                                      const Eigen::MatrixXd& residuals);

/// The same from holds (their Hold::pair and Hold::side; pair numbers must not repeat across
/// files) and their residuals against a model, one row per hold. Throws HoldsError for residuals
/// of another count, or no complete pair.
StaticFriction estimateStaticFriction(const std::vector<Hold>& holds, const Eigen::MatrixXd& residuals);

}  // namespace gravcomp::identification
