// SPDX-License-Identifier: MIT
// The rectangle metric of grasp detection (Jiang et al. 2011; Cornell, Jacquard, GG-CNN,
// GR-ConvNet): an image's top-scored predicted grasp is correct when, against at least
// one ground-truth grasp of the image, the angle gap (180-degree symmetric,
// |((a - b + 90) mod 180) - 90|) is at most `max_angle_deg` (GG-CNN rejects only a gap
// above 30 degrees) and the rectangles' IoU is above `min_iou` (strict, as max_iou >
// 0.25). The IoU is the exact area of the rectangles' intersection, where GG-CNN counts
// pixels of rasterised rectangles: on small rectangles the two differ by the raster.
#pragma once

#include <string>
#include <vector>

#include "infer/eval_set.h"

namespace graspkit::infer {

struct GraspOptions {
  double max_angle_deg = 30;  // in [0, 90]
  double min_iou = 0.25;      // in [0, 1]
};

struct GraspImageResult {
  std::string image;          // stem
  int index = 0;              // EvalSet::images index
  bool predicted = false;     // the image has a predicted grasp
  bool success = false;
  double best_iou = 0;        // best IoU among truths within the angle gap (0 without)
  double angle_gap_deg = 0;   // gap to the truth giving best_iou
};

struct GraspEvaluation {
  int images = 0;     // images with at least one ground-truth grasp
  int successes = 0;
  double accuracy = 0;
  int images_without_truth = 0;  // not scored
  std::vector<GraspImageResult> per_image;
};

// Grasps are objects whose geometry is a Grasp, and the `grasps` of any object; ground
// truth of class "negative" (Cornell's cneg rectangles) is left out. Detections are
// class-agnostic (the evaluator builds the set so).
// `held`: only the images whose entry is non-zero (every image when null).
GraspEvaluation EvaluateGrasps(const EvalSet& set, const GraspOptions& options,
                               const std::vector<char>* held = nullptr);

// The evaluation of per-image results (of images scored apart: shards of one run, in any
// order) and the count of images without truth.
GraspEvaluation GraspEvaluationOf(std::vector<GraspImageResult> per_image, int images_without_truth);

// |((a - b + pi/2) mod pi) - pi/2| in radians, mod with a non-negative result.
double GraspAngleGap(double a_rad, double b_rad);

}  // namespace graspkit::infer
