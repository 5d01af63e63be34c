// SPDX-License-Identifier: MIT
// The flags of `eval` and of the commands that evaluate like it (`report eval`), and of
// the commands that run a network (`infer`, `eval --model`): one definition, so that
// the same flags mean the same everywhere.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/cli_util.h"
#include "core/report.h"
#include "infer/evaluate.h"
#include "infer/run_inference.h"

namespace graspkit::cli {

// The flags `infer` and `eval --model` share: the model and its post-processing.
struct ModelFlags {
  std::string model, config, head = "auto", imgsz, classes, resize;
  std::vector<float> mean, std;
  infer::InferOptions options;
  std::string timings;
  // Thresholds as typed; set in `options` only when given, so that each family keeps its defaults.
  float conf = 0, iou = 0;
  int max_det = 0;
  CLI::Option *conf_flag = nullptr, *iou_flag = nullptr, *max_det_flag = nullptr;
};

infer::InferOptions ResolveModelFlags(ModelFlags& flags, bool quiet);
void AddModelFlags(CLI::App& command, ModelFlags& flags);

struct EvalFlags {
  std::string metric = "coco", iou_type = "bbox", iou_test, truth_format, detections_format, voc_offset = "one",
              det_area = "pycocotools", ties = "stable", area_ranges;
  std::optional<double> iou;
  bool overwrite = false;
  infer::EvalOptions options;
  OutputFlags output;
  ModelFlags model;
  std::string save, save_to = "coco-results";
  std::vector<double> kpt_sigmas;
  double tolerance_mm = 4, order_margin_mm = 10;  // grasp3d
  std::string shard, partial;  // eval --shard K/N --partial PART.json (infer/eval_partial.h)
};

// Every flag of eval but the output flags (--json, --quiet) and the shard flags.
void AddEvalFlags(CLI::App& command, EvalFlags& flags);
// eval's --shard and --partial.
void AddEvalShardFlags(CLI::App& command, EvalFlags& flags);

// What eval computes for `flags` (every metric, --model too; with --partial the shard's
// part, whose report says what was written); ends the command on an error. `plots`, when
// given, receives the drawings of --plots.
Report Evaluation(EvalFlags& flags, infer::EvalPlots* plots = nullptr);

}  // namespace graspkit::cli
