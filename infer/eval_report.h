// SPDX-License-Identifier: MIT
// How each metric's result is printed: text laid out like the reference tool's summary,
// and figures named for --json.
#pragma once

#include "core/report.h"
#include "infer/coco_eval.h"
#include "infer/fscore.h"
#include "infer/grasp_eval.h"
#include "infer/latency_eval.h"
#include "infer/prediction_eval.h"
#include "infer/voc_eval.h"

namespace graspkit::infer {

// keypoints: the ten stats of iouType keypoints (an evaluation run with CocoKeypointParams).
void ReportCoco(const CocoEvaluation& e, Report& report, bool keypoints = false);
void ReportVoc(const VocEvaluation& e, const char* metric, Report& report);
void ReportFScore(const FScoreEvaluation& e, const std::vector<std::string>& classes, Report& report);
void ReportGrasps(const GraspEvaluation& e, Report& report);
void ReportPredictions(const PredictionEvaluation& e, double cm_per_px, Report& report);
void ReportLatency(const LatencyEvaluation& e, Report& report);

}  // namespace graspkit::infer
