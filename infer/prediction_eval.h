// SPDX-License-Identifier: MIT
// Errors of predicted future grasp points and angles (K steps ahead per sample, as the
// moving-object grasping network predicts five) against the positions that came true.
// File schema (docs/eval.md; the sequence synthesiser writes the same): JSON
//   {"samples": [{"id": "seq3_t12", "class": "bottle",
//                 "steps": [{"x": 101.5, "y": 220.0, "angle_deg": 35.0}, ...]}]}
// or CSV with the header sample,step,x,y and optional angle_deg and class columns, step
// counted from 1. Pixels in the image frame; angles in degrees, clockwise on screen,
// compared modulo 180 (|((p - t + 90) mod 180) - 90|).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/report.h"

namespace graspkit::infer {

struct GraspPointStep {
  double x = 0, y = 0;
  std::optional<double> angle_deg;
};

struct GraspPointSequence {
  std::string id;
  std::string class_name;  // may be empty
  std::vector<GraspPointStep> steps;  // steps[k] is k + 1 steps ahead
};

// By extension: .json or .csv; a folder: every shard_*.json of graspkit sequences output,
// in name order. Fails naming file and record on a missing field, a
// non-number, a duplicate sample id or (CSV) a gap in a sample's steps.
Result<std::vector<GraspPointSequence>> ReadGraspPointSequences(const std::filesystem::path& path);

struct PredictionOptions {
  double cm_per_px = 0;  // > 0 adds centimetre figures; 0 = pixels only
  bool lenient = false;  // skip (and count) predictions for unknown samples
};

struct PredictionErrors {
  std::string class_name;  // empty: all classes
  int step = 0;            // 1..K; 0: all steps
  int points = 0;
  double mean_dx_px = 0, max_dx_px = 0, mean_dy_px = 0, max_dy_px = 0, mean_distance_px = 0;
  int angles = 0;  // points with an angle on both sides
  double mean_angle_deg = 0, max_angle_deg = 0;
};

struct PredictionEvaluation {
  std::vector<PredictionErrors> rows;  // all classes (overall, then per step), then per class
  int samples = 0;                     // truth samples with a prediction
  int samples_without_prediction = 0;
};

// Truth classes are the ones counted. Fails when a predicted sample has a different
// number of steps than its truth, or (not lenient) names a sample the truth lacks.
Result<PredictionEvaluation> EvaluatePredictions(const std::vector<GraspPointSequence>& truth,
                                                 const std::vector<GraspPointSequence>& predicted,
                                                 const std::string& predicted_path, const PredictionOptions& options,
                                                 Report& report);

// |((a - b + 90) mod 180) - 90| in degrees.
double AngleErrorDeg(double a_deg, double b_deg);

}  // namespace graspkit::infer
