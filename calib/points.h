// SPDX-License-Identifier: MIT
// Camera-to-base from matched 3-D points (absolute orientation), and applying a
// transform to points.
//
// Registration: Umeyama's closed form (no scale), then Ceres over
// sum rho(|R p_camera + t - p_base|^2) with a robust loss whose automatic scale sits
// where 5 % of Gaussian inliers would (1.818 x the median residual, chi with 3 dof).
// A low fit residual is not accuracy (Fitzpatrick: FRE does not predict TRE), so every
// point is also predicted by the transform fitted without it (leave-one-out).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calib/hand_eye.h"
#include "calib/points_io.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"

namespace graspkit::calib {

struct PointsOptions {
  std::filesystem::path camera_points;  // points in the camera frame
  std::filesystem::path base_points;    // the same points in the base frame
  LengthUnit unit = LengthUnit::kMetre; // of both files
  Loss loss = Loss::kHuber;
  double loss_scale_mm = 0;             // 0 = automatic; >= 0
  double outlier_factor = 3.0;          // residual > factor x median and > outlier_min_mm; > 1
  double outlier_min_mm = 1.0;          // >= 0
  std::filesystem::path output;         // YAML result; empty: not written
  std::string base_frame = "base";
  std::string camera_frame = "camera";
  Overwrite overwrite = Overwrite::kNo;

  Status Validate() const;
};

struct PointResidual {
  std::string name;
  double residual_mm = 0;       // |T p_camera - p_base| with every point in the fit
  double leave_one_out_mm = 0;  // the same with the transform fitted without this point
  bool outlier = false;
};

struct PointsResult {
  Rigid base_from_camera = Rigid::Identity();
  double rms_mm = -1;            // over the inliers
  double closed_form_rms_mm = -1;
  double leave_one_out_rms_mm = -1;
  std::optional<Eigen::Vector3d> std_translation_mm, std_rotation_deg;  // base axes
  std::vector<PointResidual> points;
  std::vector<std::string> warnings;
};

// Needs 3 or more points, not all on one line.
Result<PointsResult> RegisterPoints(const std::vector<Eigen::Vector3d>& camera_m, const std::vector<Eigen::Vector3d>& base_m,
                                    const std::vector<std::string>& names, const PointsOptions& options);

Result<Report> RunPoints(const PointsOptions& options);

struct ApplyOptions {
  std::filesystem::path transform;      // transform file (points_io.h)
  bool inverse = false;                 // apply child_from_parent instead
  std::filesystem::path points;         // point file; or `point`
  std::optional<Eigen::Vector3d> point; // one point, in `unit`
  LengthUnit unit = LengthUnit::kMetre; // of the points in and out
  std::filesystem::path output;         // CSV; empty: printed only
  Overwrite overwrite = Overwrite::kNo;
};

Result<Report> RunApply(const ApplyOptions& options);

}  // namespace graspkit::calib
