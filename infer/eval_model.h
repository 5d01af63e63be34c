// SPDX-License-Identifier: MIT
// `graspkit eval --model`: a network run on a test split's images and scored against its
// truth in one process, with the latency table beside the metric. The same figures as
// `graspkit infer` then `graspkit eval` on its output.
#pragma once

#include "core/error.h"
#include "core/report.h"
#include "infer/evaluate.h"
#include "infer/detection_writer.h"
#include "infer/run_inference.h"

namespace graspkit::infer {

struct EvalModelOptions {
  EvalOptions eval;      // metric, thresholds, truth; `detections` unused
  InferOptions infer;    // model and post-processing; `images` unused (the truth's images)
  DetectionOutput keep;  // where to keep the detections too (out empty: nowhere)
};

Status EvaluateModel(const EvalModelOptions& options, Report& report, EvalPlots* plots = nullptr);

}  // namespace graspkit::infer
