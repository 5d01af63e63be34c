// SPDX-License-Identifier: MIT
// COCOeval (pycocotools, cocodataset/cocoapi) reproduced rule by rule: 10 IoU thresholds
// 0.50:0.05:0.95 (np.linspace values), 101 recall points, maxDets 1/10/100 per image
// *per category*, area ranges all/small/medium/large with inclusive ends, crowd truths
// absorbing any number of detections, greedy score-order matching with fallback to the
// next-best truth, stable (mergesort) tie order, and -1 for cells without truths.
// See shared research metrics.md section 1.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/error.h"
#include "infer/eval_set.h"
#include "infer/iou_model.h"

namespace graspkit::infer {

inline constexpr int kCocoIouThresholds = 10;
inline constexpr int kCocoRecallPoints = 101;
// stats[] names in COCOeval's order.
inline constexpr std::array<const char*, 12> kCocoStatNames = {
    "AP", "AP50", "AP75", "APs", "APm", "APl", "AR1", "AR10", "AR100", "ARs", "ARm", "ARl"};

struct CocoClassFigures {
  std::string name;
  double ap = -1;    // AP @[.50:.95], all areas, 100 detections; -1 without truths
  double ap50 = -1;
  double ap75 = -1;
  double ar100 = -1;
  int truths = 0;      // not crowd
  int detections = 0;  // kept (first 100 per image)
  // Interpolated precision at the 101 recall points, IoU 0.5, all areas, 100 detections.
  std::array<double, kCocoRecallPoints> precision50{};
};

// One image's outcome at each IoU threshold, all areas, COCOeval's 100 detections per
// class: true positives, false positives (crowd and ignored matches count as neither),
// and the regular truths.
struct CocoImageCounts {
  std::array<int, kCocoIouThresholds> true_positives{}, false_positives{};
  int truths = 0;  // not crowd; missed = truths - true positives
};

struct CocoEvaluation {
  std::array<double, 12> stats{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  std::vector<CocoClassFigures> classes;
  std::vector<CocoImageCounts> images;  // in EvalSet::images order
  double ar50 = -1, ar75 = -1;  // recall at IoU 0.50 and 0.75, all areas, the last maxDets
  // With CocoParams::keep_curves, COCOeval.accumulate()'s eval arrays in numpy C order:
  // precision and scores [T][R][K][A][M], recall [T][K][A][M] (K: EvalSet::classes).
  std::vector<double> precision, scores, recall;
  // With CocoParams::keep_matches, evaluateImg's records per detection (EvalSet order):
  // its rank among its (image, class) detections by score (-1 past the last maxDets), per
  // area range its flags (bit t matched at threshold t, bit 16 + t ignored there), and per
  // area range and threshold the truth it matched (EvalSet index, -1: none):
  // matches[(d * 4 + a) * 10 + t].
  std::vector<int> ranks, matches;
  std::vector<uint32_t> flags;
};

// The IoU thresholds and recall points exactly as COCOeval's np.linspace makes them.
std::array<double, kCocoIouThresholds> CocoIouThresholds();
std::array<double, kCocoRecallPoints> CocoRecallPoints();

// Area ranges in square pixels, both ends inclusive: all, then the three whose figures are
// stats[3..5] and [9..11] (COCO's small, medium, large).
using CocoAreaRanges = std::array<std::array<double, 2>, 4>;
inline constexpr CocoAreaRanges kCocoAreaRanges = {
    {{0, 1e10}, {0, 32.0 * 32}, {32.0 * 32, 96.0 * 96}, {96.0 * 96, 1e10}}};

// COCOeval's params that graspkit lets change: areaRng (each range evaluated on its own)
// and maxDets (per image and class; detections past the last are cut before matching);
// for graspkit.COCOeval also iouThrs and recThrs (each threshold matched on its own, each
// recall point read on its own; recall points ascending). stats, the per-class figures and
// the image counts take thresholds 0 and 5 as IoU 0.50 and 0.75: they mean what they say
// with the default thresholds only.
struct CocoParams {
  CocoAreaRanges ranges = kCocoAreaRanges;
  std::array<int, 3> max_dets{1, 10, 100};
  std::array<double, kCocoIouThresholds> iou_thresholds = CocoIouThresholds();
  std::array<double, kCocoRecallPoints> recall_points = CocoRecallPoints();
  bool keep_curves = false;   // fill CocoEvaluation's precision, scores and recall
  bool keep_matches = false;  // fill CocoEvaluation's ranks, flags and matches
};

// Runs COCOeval's evaluate, accumulate and summarize over `set` with overlaps from
// `model` (built for the same set). Parallel over images, then over classes.
CocoEvaluation EvaluateCoco(const EvalSet& set, const IouModel& model, const CocoParams& params = {});

// What accumulate() reads of evaluateImg's records, for one detection kept within the last
// maxDets of its (image, class): so that images matched apart (shards of one run,
// infer/eval_partial.h) accumulate to the figures of one run.
struct CocoKeptDetection {
  int image = 0;     // EvalSet::images index
  int category = 0;  // EvalSet::classes index
  int rank = 0;      // place among its (image, class) detections by score
  double score = 0;
  // Per area range: bit t matched at threshold t, bit 16 + t ignored there.
  std::array<uint32_t, 4> flags{};
};

struct CocoMatches {
  std::vector<CocoKeptDetection> detections;  // in EvalSet::detections order
  std::vector<std::array<int, 4>> truths_not_ignored;  // per class and area range (accumulate's npig)
  std::vector<int> image_truths;  // per EvalSet image: truths neither crowd nor ignored
};

// evaluate() over every image of `set`.
CocoMatches MatchCoco(const EvalSet& set, const IouModel& model, const CocoParams& params);

// accumulate() and summarize() of `matches` (of every image of a run: one MatchCoco, or the
// union of the shards' in EvalSet order), `classes` in EvalSet order. ranks, flags and
// matches stay empty.
CocoEvaluation AccumulateCoco(const CocoMatches& matches, const std::vector<std::string>& classes,
                              const CocoParams& params);

// iouType 'keypoints': COCOeval's params (maxDets 20; areas all, medium, large) and its
// ten stats (AP, AP50, AP75, APm, APl, AR, AR50, AR75, ARm, ARl) from an evaluation run
// with them, and the ten lines _summarizeKps prints.
CocoParams CocoKeypointParams();
inline constexpr std::array<const char*, 10> kCocoKeypointStatNames = {"AP",  "AP50", "AP75", "APm",  "APl",
                                                                      "AR",  "AR50", "AR75", "ARm",  "ARl"};
std::array<double, 10> CocoKeypointStats(const CocoEvaluation& evaluation);
std::string CocoKeypointSummaryText(const CocoEvaluation& evaluation);

// The twelve lines COCOeval.summarize() prints, e.g.
// " Average Precision  (AP) @[ IoU=0.50:0.95 | area=   all | maxDets=100 ] = 0.505".
std::string CocoSummaryText(const CocoEvaluation& evaluation);

}  // namespace graspkit::infer
