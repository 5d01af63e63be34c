// SPDX-License-Identifier: MIT
// Commands of the infer library: eval.
#include <memory>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "formats/io.h"
#include "infer/evaluate.h"

namespace graspkit::cli {
namespace {

struct EvalFlags {
  std::string metric = "coco", iou_type = "bbox", iou_test, truth_format, detections_format, voc_offset = "one";
  std::optional<double> iou;
  bool overwrite = false;
  infer::EvalOptions options;
  OutputFlags output;
};

void RunEval(EvalFlags& flags) {
  infer::EvalOptions& o = flags.options;
  o.metric = OrDie(infer::ParseMetric(flags.metric));
  o.iou_type = OrDie(infer::ParseIouType(flags.iou_type));
  o.iou = flags.iou;
  o.overwrite = flags.overwrite ? Overwrite::kYes : Overwrite::kNo;
  if (!flags.iou_test.empty()) {
    if (flags.iou_test != "gt" && flags.iou_test != "ge") Die("--iou-test must be gt or ge, not '" + flags.iou_test + "'", 2);
    o.iou_test = flags.iou_test == "gt" ? infer::IouTest::kGreater : infer::IouTest::kGreaterEqual;
  }
  if (!flags.truth_format.empty()) o.truth_format = OrDie(formats::ParseFormat(flags.truth_format));
  if (!flags.detections_format.empty()) o.detections_format = OrDie(formats::ParseFormat(flags.detections_format));
  o.voc_offset = OrDie(formats::ParseVocOffset(flags.voc_offset));
  Report report;
  OrDie(infer::Evaluate(o, report));
  PrintReport(report, flags.output);
}

}  // namespace

void RegisterInferCommands(CLI::App& app) {
  auto flags = std::make_shared<EvalFlags>();
  CLI::App* eval = app.add_subcommand(
      "eval",
      "Score detections against ground truth: COCO, VOC07, VOC, DOTA AP, F-score, grasp success, "
      "prediction error, latency. Pixel frame: origin at the top-left image corner, x right, y down; "
      "VOC integers are 1-based inclusive (read shifted by -1). Angles in degrees, clockwise on screen.");
  eval->add_option("--gt", flags->options.truth,
                   "Ground truth: a dataset in any format graspkit reads (prediction: a grasp-point "
                   "sequence file, .json or .csv)");
  eval->add_option("--det", flags->options.detections,
                   "Detections: a dataset carrying scores, e.g. COCO results JSON, DOTA Task1 files, VOC per-class "
                   "files (<class>.txt or comp4_det_test_<class>.txt: image score xmin ymin xmax ymax, 1-based like "
                   "VOC XML), YOLO txt with a confidence column (prediction: sequences; latency: the timing CSV image,stage,milliseconds[,class])")
      ->required();
  eval->add_option("--metric", flags->metric, "coco | voc07 | voc | dota | fscore | grasp | prediction | latency")
      ->capture_default_str();
  eval->add_option("--iou-type", flags->iou_type,
                   "Overlap for coco and fscore: bbox (pycocotools' box IoU, no +1) | rbox | polygon (exact "
                   "polygon IoU; fscore only for now)")
      ->capture_default_str();
  eval->add_option("--iou", flags->iou,
                   "IoU threshold in [0, 1]: default 0.5 (grasp: 0.25, compared with >); coco always uses 0.50:0.05:0.95");
  eval->add_option("--iou-test", flags->iou_test,
                   "voc07, voc, dota: gt (IoU > t: py-faster-rcnn voc_eval.py, DOTA_devkit; the default) or ge "
                   "(IoU >= t: the Matlab VOC devkit)");
  eval->add_option("--conf", flags->options.confidence, "fscore: confidence threshold in [0, 1] (score >= conf counts)")
      ->capture_default_str();
  eval->add_option("--beta", flags->options.beta, "fscore: beta of F-beta (> 0; 1 = F1)")->capture_default_str();
  eval->add_option("--max-angle", flags->options.max_angle_deg,
                   "grasp: largest angle gap in degrees (180-degree symmetric) for a correct grasp")
      ->capture_default_str();
  eval->add_option("--cm-per-px", flags->options.cm_per_px, "prediction: scale for centimetre figures (0 = none)")
      ->capture_default_str();
  eval->add_option("--gt-format", flags->truth_format, "Format of --gt when detection is ambiguous");
  eval->add_option("--det-format", flags->detections_format, "Format of --det when detection is ambiguous");
  eval->add_option("--voc-offset", flags->voc_offset,
                   "VOC integers (XML and per-class detection files): one (1-based, default) or zero")
      ->capture_default_str();
  eval->add_option("--classes", flags->options.class_names, "Class names in index order (YOLO)");
  eval->add_option("--plots", flags->options.plots,
                   "Folder for plots, SVG and PNG: per-class precision-recall curves (coco, voc07, voc, dota), "
                   "the confusion matrix (fscore)");
  eval->add_flag("--overwrite", flags->overwrite, "Replace an existing --plots folder");
  eval->add_option("--threads", flags->options.threads, "Worker threads (0 = one per core); results do not depend on it")
      ->capture_default_str();
  eval->add_flag("--lenient", flags->options.lenient,
                 "Skip bad detections and detections on unknown images or classes, and count them");
  AddOutputFlags(*eval, flags->output);
  eval->callback([flags] { RunEval(*flags); });
}

}  // namespace graspkit::cli
