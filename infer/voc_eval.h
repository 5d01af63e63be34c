// SPDX-License-Identifier: MIT
// Per-class, all-images-at-once AP as Pascal VOC and DOTA_devkit compute it: detections
// of a class sorted by score over all images, each matched to the single truth of its
// image with the highest overlap *whether or not it is taken*; over the threshold and
// difficult: ignored; over it and free: TP; over it and taken: FP (no fallback, unlike
// COCO); otherwise FP. npos counts the non-difficult truths. See shared research
// metrics.md sections 2 and 3.
#pragma once

#include <string>
#include <vector>

#include "infer/eval_set.h"

namespace graspkit::infer {

enum class ApMode {
  kElevenPoint,  // VOC2007: mean over t in {0, 0.1, ..., 1} of max precision at recall >= t
  kAllPoint,     // VOC2010+: area under the monotone precision envelope
};
enum class IouTest {
  kGreater,       // ov > t: py-faster-rcnn voc_eval.py and DOTA_devkit
  kGreaterEqual,  // ov >= t: the Matlab VOC devkit and mmrotate
};
enum class Overlap {
  // Axis-aligned boxes. The devkit's +1 widths on its 1-based inclusive integers equal
  // plain widths in graspkit's pixel frame (its VOC readers shift xmin by -1), so this
  // is the devkit's overlap on VOC-read data.
  kBox,
  // DOTA_devkit: polyiou over the polygons (first ring; boxes and rotated boxes by their
  // corners), after the +1 horizontal-box prefilter.
  kDotaPolygon,
};

// The order of detections with equal scores. kStable: input order (graspkit's default,
// the same on every machine). kNumpy: the order py-faster-rcnn's voc_eval and DOTA_devkit
// get from np.argsort(-confidence) over the detections in input order, as numpy 1.24's
// quicksort leaves it (infer/numpy_argsort.h).
enum class TieOrder { kStable, kNumpy };

struct VocOptions {
  double iou_threshold = 0.5;  // in [0, 1]
  IouTest test = IouTest::kGreater;
  TieOrder ties = TieOrder::kStable;
  ApMode mode = ApMode::kElevenPoint;
  Overlap overlap = Overlap::kBox;
};

struct VocClassResult {
  std::string name;
  double ap = 0;   // NaN for an all-point class without non-difficult truths (left out of mAP)
  int npos = 0;    // non-difficult truths
  int detections = 0;
  int true_positives = 0;
  int false_positives = 0;
  std::vector<double> recall, precision;  // per detection in score order (the PR curve)
};

struct VocEvaluation {
  double map = 0;  // mean AP over the classes with a defined AP
  std::vector<VocClassResult> classes;
};

// Ties in score keep (image order, file order).
VocEvaluation EvaluateVoc(const EvalSet& set, const VocOptions& options);

// The matching of one detection, what its class's PR curve is built from: so that images
// matched apart (shards of one run, infer/eval_partial.h) give the figures of one run.
enum class VocOutcome : int { kFalsePositive = 0, kTruePositive = 1, kIgnored = 2 };
struct VocMatchedDetection {
  int index = 0;     // EvalSet::detections index
  int input = 0;     // EvalObject::input (the numpy tie order reads it)
  int category = 0;  // EvalSet::classes index
  double score = 0;
  VocOutcome outcome = VocOutcome::kFalsePositive;
};
struct VocMatches {
  std::vector<int> npos;  // per class: non-difficult truths
  std::vector<VocMatchedDetection> detections;  // in EvalSet::detections order
};

// The matching over the images whose `held` entry is non-zero (every image when null).
// Each class's detections are matched in the score order of all of them, so that ties
// resolved by numpy's argsort fall as in one run.
VocMatches MatchVoc(const EvalSet& set, const VocOptions& options, const std::vector<char>* held = nullptr);

// The PR curves and APs of `matches` (of every image of a run), `classes` in EvalSet order.
VocEvaluation AccumulateVoc(const VocMatches& matches, const std::vector<std::string>& classes,
                            const VocOptions& options);

// The two AP formulas on a PR curve, exactly as voc_ap() computes them.
double ElevenPointAp(const std::vector<double>& recall, const std::vector<double>& precision);
double AllPointAp(const std::vector<double>& recall, const std::vector<double>& precision);

}  // namespace graspkit::infer
