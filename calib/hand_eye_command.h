// SPDX-License-Identifier: MIT
// The `calib hand-eye` command: read poses, photos (or target poses) and intrinsics,
// match them, solve (hand_eye.h), write the result files, report.
#pragma once

#include <filesystem>
#include <string>

#include "calib/hand_eye.h"
#include "calib/pose_io.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"

namespace graspkit::calib {

struct HandEyeOptions {
  Setup setup = Setup::kEyeInHand;
  std::filesystem::path poses;              // robot poses (pose_io.h layouts)
  PoseFormat pose_format;                   // default: xyzw, m, base_from_gripper
  std::filesystem::path images;             // board photos, matched to poses by name or order
  std::string glob = "*";
  std::string board;                        // board spec (board.h); needed with images
  std::filesystem::path intrinsics;         // camera file (camera_io.h); needed with images or corners
  std::filesystem::path corners;            // instead of images: corner observations (corners_io.h)
  std::filesystem::path target_poses;       // instead of images: camera_from_target per pose
  PoseFormat target_format;                 // default: xyzw, m, camera_from_target
  HandEyeSolveOptions solve;
  std::filesystem::path output;             // YAML result; empty: not written
  std::filesystem::path json_output;        // JSON result (the report's figures); empty: not written
  std::string base_frame = "base";
  std::string gripper_frame = "gripper";
  std::string camera_frame = "camera";
  std::string target_frame = "target";
  Overwrite overwrite = Overwrite::kNo;

  Status Validate() const;
};

// The problem the files describe (views matched to poses, PnP not yet run).
Result<HandEyeProblem> LoadHandEyeProblem(const HandEyeOptions& options, std::vector<std::string>& warnings);

Result<Report> RunHandEye(const HandEyeOptions& options);

}  // namespace graspkit::calib
