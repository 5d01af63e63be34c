// SPDX-License-Identifier: MIT
#include "cli/eval_flags.h"

#include <array>
#include <cstdio>

#include <fmt/format.h>

#include "depth/grasp3d_eval.h"
#include "formats/io.h"
#include "formats/read_support.h"
#include "formats/yolo_yaml.h"
#include "core/shard.h"
#include "infer/eval_model.h"
#include "infer/eval_partial.h"
#include "motion/mot_eval.h"

namespace graspkit::cli {
namespace {

// --imgsz 640 or 640x480 (W x H).
void ParseImageSize(const std::string& text, int& width, int& height) {
  if (text.empty()) return;
  int w = 0, h = 0;
  char x = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d", &w, &x, &h);
  if (n == 1) h = w;
  else if (n != 3 || (x != 'x' && x != 'X')) Die("--imgsz must be N or WxH, not '" + text + "'", 2);
  if (w <= 0 || h <= 0) Die("--imgsz must be positive, not '" + text + "'", 2);
  width = w, height = h;
}

// --classes names.txt (one per line) or data.yaml (its names).
std::vector<std::string> ReadModelClasses(const std::string& file) {
  if (file.empty()) return {};
  const std::string ext = LowerExtension(file);
  if (ext == ".yaml" || ext == ".yml") {
    Report ignored;
    auto yaml = OrDie(formats::ReadDataYaml(file, ignored));
    if (!yaml.has_names) Die(file + ": no names in this data.yaml");
    return yaml.names;
  }
  return OrDie(formats::ReadClassNames(file));
}

std::array<float, 3> Triple(const std::vector<float>& v, const char* flag) {
  if (v.size() == 1) return {v[0], v[0], v[0]};
  if (v.size() != 3) Die(fmt::format("{} takes one or three values (network channel order), not {}", flag, v.size()), 2);
  return {v[0], v[1], v[2]};
}

}  // namespace

infer::InferOptions ResolveModelFlags(ModelFlags& flags, bool quiet) {
  infer::InferOptions o = flags.options;
  o.model.model = flags.model;
  o.model.config = flags.config;
  o.model.head = OrDie(infer::ParseHead(flags.head));
  ParseImageSize(flags.imgsz, o.model.width, o.model.height);
  o.model.class_names = ReadModelClasses(flags.classes);
  if (!flags.resize.empty()) {
    if (flags.resize != "letterbox" && flags.resize != "stretch") Die("--resize must be letterbox or stretch", 2);
    o.model.resize = flags.resize == "stretch" ? infer::Resize::kStretch : infer::Resize::kLetterbox;
  }
  if (flags.conf_flag && flags.conf_flag->count()) o.conf = flags.conf;
  if (flags.iou_flag && flags.iou_flag->count()) o.iou = flags.iou;
  if (flags.max_det_flag && flags.max_det_flag->count()) o.max_det = flags.max_det;
  if (!flags.mean.empty()) o.model.mean = Triple(flags.mean, "--mean");
  if (!flags.std.empty()) o.model.std = Triple(flags.std, "--std");
  o.progress = !quiet;
  return o;
}

void AddModelFlags(CLI::App& command, ModelFlags& flags) {
  command.add_option("--model", flags.model,
                     "The network: an ONNX file exported at a fixed input size, or any file OpenCV's readNet reads "
                     "(Caffe .caffemodel, TensorFlow .pb: give --config and --imgsz)")
      ->required();
  command.add_option("--config", flags.config, "readNet's second file for non-ONNX models (.prototxt, .pbtxt)");
  command.add_option("--head", flags.head,
                     "Output family: auto (from the output shapes; says what it found) | yolov8 | yolov8-obb | "
                     "yolov8-seg | yolov5 | yolov5-seg | yolact | ssd (DetectionOutput [1, 1, N, 7]: needs --classes) "
                     "(yolo11* = yolov8*)")
      ->capture_default_str();
  command.add_option("--imgsz", flags.imgsz, "Input size N or WxH; must equal the export's (default: the export's)");
  command.add_option("--classes", flags.classes,
                     "The model's class names in index order: names.txt or data.yaml (default: the model's metadata "
                     "names, else class0..)");
  flags.conf_flag = command.add_option("--conf", flags.conf,
                                       "Confidence threshold: kept when > conf (default: Ultralytics 0.25, YOLACT 0.05, SSD 0.5)");
  flags.iou_flag = command.add_option("--iou", flags.iou,
                                      "NMS IoU threshold (default: Ultralytics 0.7, YOLACT 0.5; YOLOv5's detect.py "
                                      "uses 0.45); OBB: probabilistic IoU");
  flags.max_det_flag =
      command.add_option("--max-det", flags.max_det, "Detections kept per image (default: Ultralytics 300, YOLACT 100)");
  command.add_flag("--agnostic-nms", flags.options.agnostic, "NMS across classes");
  command.add_option("--resize", flags.resize,
                     "letterbox (Ultralytics: gain min(W/w, H/h), centred, padding 114) | stretch (default: the "
                     "family's; YOLACT stretches)");
  command.add_option("--mean", flags.mean, "Per-channel mean subtracted, in pixel units (default 0)")->expected(1, 3);
  command.add_option("--std", flags.std, "Per-channel divisor, in pixel units (default 255)")->expected(1, 3);
  command.add_option("--threads", flags.options.threads,
                     "Threads: images decoded and post-processed at once, and OpenCV's for the forward pass (0 = one "
                     "per core)")
      ->capture_default_str();
  command.add_option("--streams", flags.options.streams,
                     "Forward passes at once, each on threads / streams of OpenCV's threads (0 = one per thread, at most "
                     "4: the fastest split measured here, bench/infer/RESULTS_engine.md)")
      ->capture_default_str();
  command.add_option("--timings", flags.timings,
                     "Write per-image stage times as CSV image,stage,milliseconds,class (eval --metric latency reads "
                     "it; class = the image's top detection)");
  command.add_flag("--lenient", flags.options.lenient, "Skip images that fail to decode, and count them");
}

namespace {

Report Grasp3dEvaluation(const EvalFlags& flags) {
  if (!flags.model.model.empty()) Die("--metric grasp3d scores grasps.json (graspkit grasp), not a model", 2);
  if (flags.options.truth.empty() || flags.options.detections.empty())
    Die("--metric grasp3d needs --gt TRUTH.json (graspkit scenes) and --det GRASPS.json (graspkit grasp)", 2);
  depth::Grasp3dOptions g;
  g.truth = flags.options.truth;
  g.grasps = flags.options.detections;
  g.tolerance_m = flags.tolerance_mm / 1000;
  g.order_margin_m = flags.order_margin_mm / 1000;
  if (flags.iou) g.match_iou = *flags.iou;
  Report report;
  OrDie(depth::EvaluateGrasp3d(g, report));
  return report;
}

// Tracks against truth: MOTChallenge files or folders, or datasets with track ids.
Report MotEvaluation(const EvalFlags& flags) {
  if (!flags.model.model.empty()) Die("--metric mot scores tracks (graspkit track, or any tracker's results), not a model", 2);
  if (flags.options.truth.empty() || flags.options.detections.empty())
    Die("--metric mot needs --gt TRUTH (gt.txt, a MOTChallenge sequence or split, or a dataset with track ids) and "
        "--det TRACKS (results .txt, a folder of SEQ.txt, or a dataset with track ids)", 2);
  motion::MotEvalOptions m;
  m.truth = flags.options.truth;
  m.results = flags.options.detections;
  if (!flags.truth_format.empty()) m.read.format = OrDie(formats::ParseFormat(flags.truth_format));
  m.read.voc_offset = OrDie(formats::ParseVocOffset(flags.voc_offset));
  m.read.lenient = flags.options.lenient;
  if (flags.iou) m.metrics.threshold = *flags.iou;
  Report report;
  OrDie(motion::EvaluateMot(m, report));
  return report;
}

}  // namespace

Report Evaluation(EvalFlags& flags, infer::EvalPlots* plots) {
  const bool sharded = !flags.shard.empty() || !flags.partial.empty();
  if (sharded && (flags.metric == "grasp3d" || flags.metric == "mot"))
    Die("--shard and --partial are for coco, voc07, voc, dota, fscore, grasp and prediction, not " + flags.metric, 2);
  if (flags.metric == "grasp3d") return Grasp3dEvaluation(flags);
  if (flags.metric == "mot") return MotEvaluation(flags);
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
  if (flags.det_area != "pycocotools" && flags.det_area != "shape") Die("--det-area must be pycocotools or shape", 2);
  if (flags.ties != "stable" && flags.ties != "numpy") Die("--ties must be stable or numpy", 2);
  o.ties = flags.ties == "numpy" ? infer::TieOrder::kNumpy : infer::TieOrder::kStable;
  if (!flags.area_ranges.empty()) o.area_ranges = OrDie(infer::ParseAreaRanges(flags.area_ranges));
  o.kpt_sigmas = flags.kpt_sigmas;
  o.detection_area = flags.det_area == "shape" ? infer::EvalSetOptions::DetectionArea::kShape
                                               : infer::EvalSetOptions::DetectionArea::kPycocotools;
  Report report;
  if (sharded) {
    if (flags.partial.empty()) Die("--shard needs --partial PART.json: where the shard writes what `graspkit merge` reads", 2);
    if (!flags.model.model.empty())
      Die("--partial scores detections (--det); run the network per shard with `graspkit infer --shard K/N` first", 2);
    if (o.detections.empty()) Die("--det is required", 2);
    const Shard shard = flags.shard.empty() ? Shard{} : OrDie(ParseShard(flags.shard));
    OrDie(infer::EvaluatePart(o, shard, flags.partial, report));
    return report;
  }
  if (!flags.model.model.empty()) {
    if (!o.detections.empty()) Die("give --det (detections made elsewhere) or --model (run the network), not both", 2);
    infer::EvalModelOptions m;
    m.eval = o;
    flags.model.options.threads = o.threads;
    m.infer = ResolveModelFlags(flags.model, flags.output.quiet);
    m.keep = {flags.save_to, flags.save, o.overwrite, flags.model.timings, {}};
    OrDie(infer::EvaluateModel(m, report, plots));
    return report;
  }
  if (o.detections.empty()) Die("--det or --model is required", 2);
  OrDie(infer::Evaluate(o, report, plots));
  return report;
}


void AddEvalShardFlags(CLI::App& command, EvalFlags& flags) {
  command.add_option("--shard", flags.shard,
                     "Evaluate only this shard's images: K/N (K in 0..N-1) | auto (GRASPKIT_SHARD and "
                     "GRASPKIT_SHARDS, else a Slurm job array's task) | auto/N (N shards, the index from "
                     "GRASPKIT_SHARD, Slurm or Kubernetes' JOB_COMPLETION_INDEX). Images are split by the hash of "
                     "their path in the truth; needs --partial");
  command.add_option("--partial", flags.partial,
                     "Write this shard's matching to PART.json (atomic; --overwrite replaces one) instead of the "
                     "figures; `graspkit merge PART...` of every shard's part prints what one eval prints. Without "
                     "--shard: one part of the whole run. Metrics coco, voc07, voc, dota, fscore, grasp, prediction; "
                     "not with --plots or --model");
}

void AddEvalFlags(CLI::App& command, EvalFlags& flags) {
  flags.model.options.conf = 0.001f;  // Ultralytics' val: every candidate counts towards AP (--det-conf overrides)
  command.add_option("--gt", flags.options.truth,
                   "Ground truth: a dataset in any format graspkit reads (prediction: a grasp-point "
                   "sequence file, .json or .csv; grasp3d: the truth.json of graspkit scenes)");
  command.add_option("--det", flags.options.detections,
                   "Detections: a dataset carrying scores, e.g. COCO results JSON, DOTA Task1 files, VOC per-class "
                   "files (<class>.txt or comp4_det_test_<class>.txt: image score xmin ymin xmax ymax, 1-based like "
                   "VOC XML), YOLO txt with a confidence column (prediction: sequences; latency: the timing CSV image,stage,milliseconds[,class]; grasp3d: the grasps.json of graspkit grasp)")
      ;
  command.add_option("--metric", flags.metric, "coco | voc07 | voc | dota | fscore | grasp | prediction | latency | grasp3d | mot")
      ->capture_default_str();
  command.add_option("--iou-type", flags.iou_type,
                   "Overlap for coco and fscore: bbox (pycocotools' box IoU, no +1) | segm | rbox | polygon (exact "
                   "polygon IoU) | keypoints (coco: pycocotools' OKS, maxDets 20, areas all / medium / large, ten "
                   "stats)")
      ->capture_default_str();
  command.add_option("--iou", flags.iou,
                   "IoU threshold in [0, 1]: default 0.5 (grasp: 0.25, compared with >); coco always uses 0.50:0.05:0.95");
  command.add_option("--iou-test", flags.iou_test,
                   "voc07, voc, dota: gt (IoU > t: py-faster-rcnn voc_eval.py, DOTA_devkit; the default) or ge "
                   "(IoU >= t: the Matlab VOC devkit)");
  command.add_option("--conf", flags.options.confidence, "fscore: confidence threshold in [0, 1] (score >= conf counts)")
      ->capture_default_str();
  command.add_option("--beta", flags.options.beta, "fscore: beta of F-beta (> 0; 1 = F1)")->capture_default_str();
  command.add_option("--max-angle", flags.options.max_angle_deg,
                   "grasp: largest angle gap in degrees (180-degree symmetric) for a correct grasp")
      ->capture_default_str();
  command.add_option("--cm-per-px", flags.options.cm_per_px, "prediction: scale for centimetre figures (0 = none)")
      ->capture_default_str();
  command.add_option("--kpt-sigmas", flags.kpt_sigmas,
                   "coco --iou-type keypoints: the OKS sigma of each keypoint, in order (default: COCO's 17 person "
                   "sigmas)")
      ->delimiter(',');
  command.add_option("--per-image", flags.options.per_image_iou,
                   "coco: per-image true and false positives and misses at this IoU (0.5, 0.55, ... 0.95; all areas, "
                   "100 detections per class) in --json's per_image");
  command.add_option("--area-ranges", flags.area_ranges,
                   "coco: extra area ranges name:min:max,... in square pixels, both ends inclusive (max may be inf), "
                   "each evaluated as COCOeval evaluates small / medium / large; rows of AP and AR100 beside the twelve "
                   "stats, which stay as they are");
  command.add_option("--ties", flags.ties,
                   "voc07, voc, dota: order of equal scores: stable (input order, every machine alike) | numpy (as "
                   "py-faster-rcnn and DOTA_devkit get it from np.argsort(-confidence) with numpy 1.24's quicksort; "
                   "all-point AP can differ in the 6th decimal when scores are rounded)")
      ->capture_default_str();
  command.add_option("--det-area", flags.det_area,
                   "coco, segm: the detections' area for the area ranges: pycocotools (its loadRes: bbox[2] * "
                   "bbox[3] whenever the first result has a bbox, the mask's area otherwise) | shape (the mask's or "
                   "polygon's own area: a deliberate deviation)")
      ->capture_default_str();
  command.add_option("--tolerance-mm", flags.tolerance_mm,
                   "grasp3d: a grasp point within this distance of the truth succeeds (default 4: the thesis gripper's "
                   "(5.5 - 4.7) / 2 cm)");
  command.add_option("--order-margin-mm", flags.order_margin_mm,
                   "grasp3d: pick-order pairs count when their true tops differ by more than this (default 10)");
  command.add_option("--gt-format", flags.truth_format, "Format of --gt when detection is ambiguous");
  command.add_option("--det-format", flags.detections_format, "Format of --det when detection is ambiguous");
  command.add_option("--voc-offset", flags.voc_offset,
                   "VOC integers (XML and per-class detection files): one (1-based, default) or zero")
      ->capture_default_str();
  command.add_option("--classes", flags.options.class_names, "Class names in index order (YOLO)");
  command.add_option("--plots", flags.options.plots,
                   "Folder for plots, SVG and PNG: per-class precision-recall curves (coco, voc07, voc, dota), "
                   "the confusion matrix (fscore)");
  command.add_flag("--overwrite", flags.overwrite, "Replace an existing --plots folder (eval: or --partial file)");
  command.add_option("--threads", flags.options.threads, "Worker threads (0 = one per core); results do not depend on it")
      ->capture_default_str();
  command.add_flag("--lenient", flags.options.lenient,
                 "Skip bad detections and detections on unknown images or classes, and count them");
  // eval --model: run the network on --gt's images first (the same flags as infer).
  command.add_option("--model", flags.model.model,
                   "Run this network (ONNX) on --gt's images instead of reading --det; prints the latency table too");
  command.add_option("--head", flags.model.head, "eval --model: as infer --head")->capture_default_str();
  command.add_option("--imgsz", flags.model.imgsz, "eval --model: as infer --imgsz");
  command.add_option("--model-classes", flags.model.classes, "eval --model: as infer --classes");
  flags.model.conf_flag = command.add_option("--det-conf", flags.model.conf,
                                            "eval --model: the network's confidence threshold (as infer --conf; "
                                            "default 0.001: AP wants every candidate)");
  flags.model.iou_flag = command.add_option("--nms-iou", flags.model.iou, "eval --model: as infer --iou");
  flags.model.max_det_flag = command.add_option("--max-det", flags.model.max_det, "eval --model: as infer --max-det");
  command.add_flag("--agnostic-nms", flags.model.options.agnostic, "eval --model: as infer --agnostic-nms");
  command.add_option("--timings", flags.model.timings, "eval --model: as infer --timings");
  command.add_option("--save", flags.save, "eval --model: keep the detections here too");
  command.add_option("--save-to", flags.save_to, "eval --model: format of --save, as infer --to")->capture_default_str();
}

}  // namespace graspkit::cli
