// SPDX-License-Identifier: MIT
// Non-maximum suppression as the reference post-processing of each family does it.
#pragma once

#include <vector>

namespace graspkit::infer {

// A candidate detection in network-input pixels, before suppression.
struct Candidate {
  // Axis-aligned: x0, y0, x1, y1. Rotated: centre (x0, y0), size (x1, y1) and angle_rad.
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float angle_rad = 0;
  float score = 0;
  int category = 0;  // class index of the model
  int anchor = 0;    // where its extra values (mask coefficients) are
};

// Torchvision's nms as Ultralytics and YOLOv5 call it: boxes shifted by category *
// 7680 px (none when `agnostic`), sorted by score, a box suppressed when its IoU with a
// kept box exceeds `iou` (float32 arithmetic, as the reference's). Returns indices into
// `candidates`, best first, at most `max_kept`.
std::vector<int> ClassNms(const std::vector<Candidate>& candidates, float iou, bool agnostic, int max_kept);

// Ultralytics' rotated NMS: probabilistic IoU (Gaussian Bhattacharyya) between the
// rotated boxes and Fast NMS: a box is dropped when any better-scored box of its class
// overlaps it by >= `iou`, even one that was itself dropped.
std::vector<int> RotatedFastNms(const std::vector<Candidate>& candidates, float iou, bool agnostic, int max_kept);

// Ultralytics' batch_probiou of two rotated boxes (cx, cy, w, h, angle).
float ProbIou(const Candidate& a, const Candidate& b);

// Ultralytics keeps at most 30000 candidates, the best scored, before NMS.
constexpr int kMaxNmsCandidates = 30000;
// Torchvision's batched NMS offset per category (Ultralytics max_wh).
constexpr float kClassOffset = 7680.f;

}  // namespace graspkit::infer
