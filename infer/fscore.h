// SPDX-License-Identifier: MIT
// Precision, recall and F-beta at one IoU and one confidence threshold, per class and
// overall, the confidence that maximises F-beta, and a confusion matrix.
//
// Matching (per image and class, one to one): detections with score >= conf in score
// order (ties: file order), each taking the free truth with the highest IoU >= iou (as
// COCO: a detection whose best truth is taken falls back to the next free one). Truths
// that are crowd or difficult are ignored: a detection on one is neither TP nor FP, and
// an unmatched one is no FN. "Overall" is micro-averaged (TP, FP, FN summed over
// classes); the macro mean of the per-class F is given too. 0/0 counts as 0.
#pragma once

#include <string>
#include <vector>

#include "infer/eval_set.h"
#include "infer/iou_model.h"

namespace graspkit::infer {

struct FScoreOptions {
  IouType iou_type = IouType::kBbox;  // kSegm is not supported
  double iou_threshold = 0.5;         // in [0, 1]
  double confidence = 0.5;            // in [0, 1]
  double beta = 1;                    // > 0
};

struct FScoreCounts {
  std::string name;
  int tp = 0, fp = 0, fn = 0;
  double precision = 0, recall = 0, f = 0;
  double best_confidence = 0;  // the confidence threshold with the highest F (highest on ties)
  double best_f = 0;
};

struct FScoreEvaluation {
  std::vector<FScoreCounts> classes;
  FScoreCounts overall;  // micro
  double macro_f = 0;    // mean of the classes' F over classes with truths or detections
  // confusion[t][p]: truths of class t matched (class-agnostically) by a detection of class
  // p; index classes.size() is "background": missed truths in the last column, detections
  // on nothing in the last row.
  std::vector<std::vector<int>> confusion;
};

FScoreEvaluation EvaluateFScore(const EvalSet& set, const FScoreOptions& options);

// The matchings of each detection, what the counts are made from: so that images matched
// apart (shards of one run, infer/eval_partial.h) give the figures of one run.
enum class FScoreOutcome : int { kFalsePositive = 0, kTruePositive = 1, kIgnored = 2 };
struct FScoreMatchedDetection {
  int index = 0;     // EvalSet::detections index
  int category = 0;  // EvalSet::classes index
  double score = 0;
  FScoreOutcome outcome = FScoreOutcome::kFalsePositive;  // matched within its class at confidence 0
};
struct FScoreMatches {
  std::vector<int> npos;  // per class: truths neither crowd nor difficult
  std::vector<FScoreMatchedDetection> detections;  // in EvalSet::detections order
  std::vector<std::vector<int>> confusion;  // as FScoreEvaluation::confusion (sums over images)
};

// The matchings over the images whose `held` entry is non-zero (every image when null).
FScoreMatches MatchFScore(const EvalSet& set, const FScoreOptions& options, const std::vector<char>* held = nullptr);

// The figures of `matches` (of every image of a run), `classes` in EvalSet order.
FScoreEvaluation AccumulateFScore(const FScoreMatches& matches, const std::vector<std::string>& classes,
                                  const FScoreOptions& options);

// (1 + beta^2) P R / (beta^2 P + R), 0 when P = R = 0.
double FBeta(double precision, double recall, double beta);

}  // namespace graspkit::infer
