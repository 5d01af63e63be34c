// SPDX-License-Identifier: MIT
// Synthetic hand-eye data with known truth, for `calib simulate`, the tests and the
// accuracy benchmark.
//
// Geometry: eye-in-hand puts the board on the table 0.6 m in front of the base and the
// camera on the flange (hand-eye rotation 10-50 deg, translation 5-15 cm per axis,
// random); eye-to-hand puts the camera 1.2 m above the workspace looking down and the
// board on the flange 10 cm out. Views look at the board from 0.4-0.7 m, tilted up to
// 40 deg in any direction and rolled up to +-60 deg, all corners in the image.
// Noise (per axis, Gaussian): the reported robot pose is the true one perturbed by
// (rot_noise_deg, trans_noise_mm); the board pose the camera sees is perturbed by the
// same amounts before its corners are projected and get pixel_noise_px. Outlier poses
// (round(outliers x poses) of them) get a gross robot-pose error of exactly
// outlier_rot_deg about a random axis and outlier_trans_mm in a random direction.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "calib/hand_eye.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"

namespace graspkit::calib {

struct SimulationOptions {
  Setup setup = Setup::kEyeInHand;
  int poses = 10;                 // >= 3
  double rot_noise_deg = 0.1;     // >= 0
  double trans_noise_mm = 1.0;    // >= 0
  double pixel_noise_px = 0.3;    // >= 0
  double outliers = 0.0;          // fraction of poses, in [0, 0.5]
  double outlier_rot_deg = 5.0;   // >= 0
  double outlier_trans_mm = 50.0; // >= 0
  uint64_t seed = 1;
  std::string board = "chessboard:9x6:0.03";
  // The printed board's size over the spec's (0.98: printed at 98 %): corners are seen on
  // the printed board, while corners.json names the spec. > 0.
  double board_print_scale = 1.0;
  Camera camera = DefaultCamera();
  bool render = false;            // also write rendered board images
  std::filesystem::path out;      // `calib simulate`: the output folder
  Overwrite overwrite = Overwrite::kNo;

  static Camera DefaultCamera();  // 1280 x 1024, f 1000 px, no distortion
  Status Validate() const;
};

struct Simulation {
  HandEyeProblem problem;              // noisy robot poses and noisy corners
  BoardSpec board;
  Rigid true_x, true_b;                // see hand_eye.h for X and B
  std::vector<Rigid> true_base_from_gripper;
  std::vector<Rigid> true_camera_from_target;  // before the camera-pose noise
  std::vector<Rigid> seen_camera_from_target;  // after it: what the corners were projected from
  std::vector<bool> outlier;
};

Result<Simulation> Simulate(const SimulationOptions& options);

// `calib simulate`: writes poses/N.yaml (base_from_gripper as the robot reports it),
// corners.json, camera.yaml, truth.yaml and, with render, images/N.png.
Result<Report> RunSimulate(const SimulationOptions& options);

}  // namespace graspkit::calib
