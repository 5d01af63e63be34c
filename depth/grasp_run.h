// SPDX-License-Identifier: MIT
// `graspkit grasp`: per image, per detected or labelled object, the grasp point from the
// registered depth image, its approach, normal, yaw and width, the pick order with its
// reason and, with an arm, the joint angles or why the arm cannot reach it. One JSON per
// run (docs/depth.md "grasps.json"), images with the grasps drawn on request.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::depth {

struct GraspOptions {
  std::filesystem::path images;            // colour images (for --draw and size checks); may be empty
  std::filesystem::path depth;             // depth images, matched to the detections' images by name
  std::filesystem::path camera;            // intrinsics (any file calib reads)
  std::filesystem::path detections;        // any dataset format graspkit reads
  formats::ReadOptions read;
  std::filesystem::path base_from_camera;  // optional: a transform file naming base_from_camera
  std::filesystem::path rules;             // optional RULES.yaml
  std::filesystem::path arm;               // optional ARM.yaml
  std::filesystem::path draw;              // optional folder of drawn images
  std::filesystem::path learn_priors;      // optional: write RULES.yaml with priors measured here
  double depth_scale = 0.001;              // metres per unit of 16-bit depth images
  double min_score = 0;                    // detections below are skipped
  bool lenient = false;                    // skip and count bad images / objects instead of failing
  int threads = 0;
  bool progress = false;
  Overwrite overwrite = Overwrite::kNo;
};

Status RunGrasp(const std::filesystem::path& out, const GraspOptions& options, Report& report);

}  // namespace graspkit::depth
