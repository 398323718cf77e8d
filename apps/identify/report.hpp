#pragma once
// gravcomp-identify's report: markdown, a JSON of the numbers, and a PNG drawn by matplotlib
// (python3) when it is there; without it the report says so and the rest is written.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/identification/mounting.hpp"
#include "gravcomp/identification/result.hpp"

namespace gravcomp::identify {

struct ReportData {
  std::string urdf, out_urdf;
  std::vector<std::string> holds_files;
  std::vector<std::string> joint_names, link_names;
  identification::Result result;
  Eigen::VectorXd rms_before, rms_after;  ///< per joint, N m or N
  Eigen::VectorXd largest_torque;         ///< per joint, over the holds
  Eigen::VectorXd held_out_rms;           ///< per joint, k-fold prediction error; empty without enough holds
  double held_out_worst = 0.0;
  int folds = 0;
  bool mounting_estimated = false, bias_estimated = false;
  identification::MountingResult mounting;
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  std::vector<std::string> cleared_links, folded_joints, warnings;
};

/// Writes `path` (markdown), its .json and, when python3 with matplotlib runs, its .png. Returns
/// a note for the user when the PNG could not be drawn (empty otherwise). Throws std::runtime_error
/// when a file cannot be written.
std::string writeReport(const std::string& path, const ReportData& data);

}  // namespace gravcomp::identify
