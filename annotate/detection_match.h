// SPDX-License-Identifier: MIT
// A simple one-image matching of detections to ground truth, for drawing: greedy by
// descending score, same class, IoU >= threshold. It is not the evaluator's matching
// (infer/, which reproduces each reference tool's rules); annotate may not depend on
// infer, and a picture needs only "matched / false positive / missed".
#pragma once

#include <vector>

#include "core/dataset.h"

namespace graspkit::annotate {

// IoU of two geometries in an image of width x height: exact for two axis-aligned boxes;
// otherwise both are rasterised as COCO masks (polygons through pycocotools' rule,
// circles as 64-gons) and compared pixel by pixel. Without an image size, or for point
// sets and polylines, their bounding boxes are compared.
double GeometryIou(const Geometry& a, const Geometry& b, int width, int height);

struct DetectionMatch {
  std::vector<int> truth_of_detection;  // per detection: matched truth index, or -1 (false positive)
  std::vector<int> detection_of_truth;  // per truth: matched detection index, or -1 (missed)
  std::vector<double> iou_of_detection; // IoU with the matched truth, 0 when unmatched
};

// Detections are taken by descending score (a missing score counts as 0, ties in input
// order); each takes the unmatched truth of its category with the highest IoU, when
// that IoU >= iou_threshold.
DetectionMatch MatchDetections(const std::vector<Object>& truth, const std::vector<Object>& detections,
                               double iou_threshold, int width, int height);

}  // namespace graspkit::annotate
