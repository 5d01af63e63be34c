// SPDX-License-Identifier: MIT
#include "infer/eval_model.h"

#include <fmt/format.h>

#include "formats/format.h"

namespace graspkit::infer {

Status EvaluateModel(const EvalModelOptions& options, Report& report, EvalPlots* plots) {
  EvalOptions eval = options.eval;
  eval.detections = options.infer.model.model;  // named in messages about detections
  if (auto valid = eval.Validate(); !valid) return valid;
  if (eval.metric == Metric::kLatency || eval.metric == Metric::kPrediction || eval.metric == Metric::kGrasp) {
    return Fail(fmt::format("eval --model scores detections (coco, voc07, voc, dota, fscore), not {}",
                            MetricName(eval.metric)));
  }
  if (!options.keep.out.empty()) GRASPKIT_RETURN_IF_ERROR(ValidateOutput(options.keep));
  formats::ReadOptions read;
  read.class_names = eval.class_names;
  read.lenient = eval.lenient;
  read.voc_offset = eval.voc_offset;
  read.format = eval.truth_format;
  GRASPKIT_TRY(const Dataset truth, formats::Read(eval.truth, read, report));
  InferOptions infer = options.infer;
  infer.images = eval.truth;
  GRASPKIT_TRY(Model model, Model::Open(infer.model, report));
  std::unique_ptr<DetectionWriter> keep;
  if (!options.keep.out.empty()) {
    GRASPKIT_TRY(keep, DetectionWriter::Open(options.keep, truth));
  }
  GRASPKIT_TRY(const InferRun run, RunInference(infer, model, truth, report));
  if (keep) GRASPKIT_RETURN_IF_ERROR(keep->Finish(run, report));
  EvalSetOptions set_options;
  set_options.detections_path = eval.detections.string();
  set_options.lenient = eval.lenient;
  set_options.detection_area = eval.detection_area;
  GRASPKIT_TRY(const EvalSet set, BuildEvalSet(truth, run.detections, set_options, report));
  Report inference;
  ReportInferRun(run, model, inference);
  GRASPKIT_RETURN_IF_ERROR(EvaluateSet(eval, set, report, plots));
  report.text() += "\n" + inference.text();
  report.figures()["inference"] = inference.figures();
  return {};
}

}  // namespace graspkit::infer
