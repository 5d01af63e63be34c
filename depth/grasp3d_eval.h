// SPDX-License-Identifier: MIT
// `graspkit eval --metric grasp3d`: grasps.json (graspkit grasp) against truth.json
// (graspkit scenes, or a user's truth in the same schema). Per image, predicted objects
// are matched to labelled truth objects of the same class by box IoU (greedy, highest
// first); figures are in the camera frame, which both files always have:
//
// - grasp point position error (mean / median / max mm, per class and all) of the truth
//   objects free to pick now (nothing rests on them) whose grasp point the camera sees;
//   the others (carrying an object, hidden, out of view) are counted and scored apart,
// - approach and normal angle errors (degrees),
// - success: the share of truth objects whose matched grasp is within the tolerance,
// - grasp points found: the share of truth objects with a matched grasp,
// - pick order: pairwise order accuracy over pairs whose true top heights differ by more
//   than order_margin_m, over support pairs (A rests on B: A first), Kendall's tau per
//   scene (mean), and the share of scenes whose first pick has nothing resting on it,
// - time per object (min / mean / max ms).
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/report.h"

namespace graspkit::depth {

struct Grasp3dOptions {
  std::filesystem::path truth;   // truth.json
  std::filesystem::path grasps;  // grasps.json
  double tolerance_m = 0.004;    // the gripper's tolerance: (5.5 - 4.7) / 2 cm, the thesis' gripper
  double match_iou = 0.5;
  double order_margin_m = 0.01;
};

Status EvaluateGrasp3d(const Grasp3dOptions& options, Report& report);

}  // namespace graspkit::depth
