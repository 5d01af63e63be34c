// SPDX-License-Identifier: MIT
// Camera intrinsics from photos of a board: OpenCV's calibrateCamera (or
// fisheye::calibrate) for the start, then a Ceres refinement of every corner's
// reprojection error to full convergence, with parameter standard deviations.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calib/board.h"
#include "calib/camera.h"
#include "calib/views.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"

namespace graspkit::calib {

struct IntrinsicsOptions {
  std::filesystem::path images;           // folder of board photos
  std::string glob = "*";                 // only the photos whose file name matches
  std::string board;                      // board spec (see board.h)
  CameraModel model = CameraModel::kPinhole;
  bool fix_principal_point = false;       // cx, cy stay at the image centre
  bool fix_aspect_ratio = false;          // fy = fx
  bool zero_tangent = false;              // pinhole p1 = p2 = 0
  bool fix_k3 = false;                    // pinhole k3 = 0
  double outlier_factor = 2.0;            // image RMS > factor x overall RMS is an outlier; > 1
  int min_views = 3;                      // photos that must show the board; >= 3
  bool held_out = true;                   // leave-one-out over the views (needs at least 4)
  std::filesystem::path output;           // OpenCV FileStorage YAML; empty: not written
  std::filesystem::path ros_output;       // ROS camera_info YAML; empty: not written
  std::string camera_name = "camera";     // camera_name in the ROS file
  Overwrite overwrite = Overwrite::kNo;

  // Names the field, its value and the rule it breaks.
  Status Validate() const;
  // The equivalent cv::calibrateCamera (or cv::fisheye::calibrate) flags.
  int OpenCvFlags() const;
};

struct ImageError {
  std::string name;
  int corners = 0;
  double rms_px = 0;
  bool outlier = false;
  // Leave-one-out: RMS of this view's corners after PnP with the intrinsics solved
  // without it; -1 when not computed.
  double held_out_px = -1;
};

struct IntrinsicsResult {
  Camera camera;
  double rms_px = -1;              // over every corner of every view; -1 until solved
  double opencv_rms_px = -1;       // what OpenCV's own solver reached on the same corners
  std::vector<double> std_dev;     // of [fx, fy, cx, cy, distortion...]; 0 where held fixed
  // Leave-one-out over the views (warm-started from the full solution): the RMS over
  // every corner, each view posed by PnP with the intrinsics solved without it (the
  // honest figure: a view the fit has not seen); and the largest change of fx, fy
  // without one view (px). -1 when not computed.
  double held_out_rms_px = -1;
  double held_out_max_focal_change_px = -1;
  std::vector<ImageError> images;  // views with the board, in name order
  std::vector<std::string> not_found;
};

// Calibrates from views already detected (tests and simulation use this directly).
Result<IntrinsicsResult> CalibrateIntrinsics(const Views& views, const BoardSpec& board,
                                             const IntrinsicsOptions& options);

// The whole command: detect, calibrate, write the outputs, report.
Result<Report> RunIntrinsics(const IntrinsicsOptions& options);

}  // namespace graspkit::calib
