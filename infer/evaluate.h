// SPDX-License-Identifier: MIT
// `graspkit eval`: reads ground truth and detections (any format formats::Read knows),
// runs one metric preset and fills a Report: a text table laid out like the reference
// tool's summary, and figures named for --json.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/detections.h"
#include "formats/format.h"
#include "infer/coco_eval.h"
#include "infer/eval_set.h"
#include "infer/fscore.h"
#include "infer/grasp_eval.h"
#include "infer/iou_model.h"
#include "infer/plot_canvas.h"
#include "infer/voc_eval.h"

namespace graspkit::infer {

enum class Metric { kCoco, kVoc07, kVoc, kDota, kFScore, kGrasp, kPrediction, kLatency };
// coco, voc07, voc, dota, fscore, grasp, prediction, latency
const char* MetricName(Metric metric);
Result<Metric> ParseMetric(const std::string& name);
Result<IouType> ParseIouType(const std::string& name);

// A custom area range for coco (faster-coco-eval's custom areaRng): square pixels, both
// ends inclusive.
struct AreaRange {
  std::string name;
  double min_px2 = 0, max_px2 = 0;  // 0 <= min <= max
};
// "name:min:max,..." (max may be "inf").
Result<std::vector<AreaRange>> ParseAreaRanges(const std::string& text);

struct EvalOptions {
  Metric metric = Metric::kCoco;
  std::filesystem::path truth;       // dataset (prediction: sequences .json/.csv; latency: unused)
  std::filesystem::path detections;  // detections (latency: the timing log)
  std::optional<formats::Format> truth_format, detections_format;  // detected when empty
  std::vector<std::string> class_names;  // for formats with class indices (YOLO)
  formats::VocOffset voc_offset = formats::VocOffset::kOneBased;  // VOC XML and per-class files, both sides
  IouType iou_type = IouType::kBbox;     // coco and fscore; voc/dota fix their own
  std::optional<double> iou;             // in [0, 1]; default 0.5 (grasp: 0.25); not coco
  std::optional<IouTest> iou_test;       // voc, voc07, dota: default > (their references)
  TieOrder ties = TieOrder::kStable;     // voc, voc07, dota: order of equal scores
  std::vector<AreaRange> area_ranges;    // coco: extra rows (AP, AR100) beside the twelve stats
  std::vector<double> kpt_sigmas;        // coco, keypoints: one per keypoint; empty = COCO's 17 person sigmas
  // coco: per-image true and false positives and misses at this IoU threshold (one of
  // COCOeval's ten, 0.50:0.05:0.95) in the figures; unset: none.
  std::optional<double> per_image_iou;
  double confidence = 0.5;               // fscore, in [0, 1]
  double beta = 1;                       // fscore, > 0
  double max_angle_deg = 30;             // grasp, in [0, 90]
  double cm_per_px = 0;                  // prediction, >= 0 (0 = no centimetres)
  // coco with segm / polygon IoU: the detections' area-range area (kPycocotools: the box's
  // when the first result has a bbox, as loadRes; kShape: the mask's own).
  EvalSetOptions::DetectionArea detection_area = EvalSetOptions::DetectionArea::kPycocotools;
  bool lenient = false;
  int threads = 0;  // worker threads, >= 0; 0 = one per core (results do not depend on it)
  // coco, voc07, voc, dota: per-class precision-recall curves; fscore: the confusion
  // matrix; each as .svg and .png in this folder (empty: none).
  std::filesystem::path plots;
  Overwrite overwrite = Overwrite::kNo;  // replace an existing plots folder

  // Names the field, the value and the rule it breaks.
  Status Validate() const;
};

// The drawings of coco, voc07, voc, dota (a precision-recall curve per class) and fscore
// (the confusion matrix), each named as --plots names its files ("pr_cup", "confusion").
using EvalPlots = std::vector<std::pair<std::string, PlotCanvas>>;

// The inputs of the detection metrics as Evaluate reads them (the EvalSet points into them).
struct EvalInputs {
  Dataset truth, detections;
  formats::DetectionTable table;
};
// Reads options.truth and options.detections for the detection metrics (coco, voc07,
// voc, dota, fscore, grasp); what reading counts goes to `report`.
Result<EvalSet> ReadEvalSet(const EvalOptions& options, EvalInputs& inputs, Report& report);

// The image names coco's per-image rows carry, in EvalSet::images order.
struct CocoImageName {
  std::string path;
  std::optional<int64_t> id;
};
// How eval reports coco: the summary and class table of `main`, then (options.area_ranges)
// the rows of `range_groups` (one evaluation per three ranges, in order, each run with
// the ranges in the three ranged slots), then (options.per_image_iou) the per-image rows.
void ReportCocoRun(const EvalOptions& options, const CocoEvaluation& main,
                   const std::vector<CocoEvaluation>& range_groups, const std::vector<CocoImageName>& images,
                   Report& report);
// Each metric's options as eval sets them from EvalOptions.
VocOptions VocOptionsOf(const EvalOptions& options);  // voc07, voc, dota
FScoreOptions FScoreOptionsOf(const EvalOptions& options);
GraspOptions GraspOptionsOf(const EvalOptions& options);
// The CocoParams of the options (keypoints: COCOeval's), and of the k-th area-range group.
CocoParams CocoParamsOf(const EvalOptions& options);
CocoParams CocoAreaRangeParams(const EvalOptions& options, size_t group);

// `plots`, when given, receives the drawings whether or not options.plots writes them.
Status Evaluate(const EvalOptions& options, Report& report, EvalPlots* plots = nullptr);

// The detection metrics (coco, voc07, voc, dota, fscore, grasp) of `set`, truth and
// detections already brought together (eval --model builds it from a network's output).
Status EvaluateSet(const EvalOptions& options, const EvalSet& set, Report& report, EvalPlots* plots = nullptr);

}  // namespace graspkit::infer
