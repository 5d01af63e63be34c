// SPDX-License-Identifier: MIT
#include "infer/evaluate.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <tbb/global_control.h>

#include <fmt/format.h>

#include "core/files.h"
#include "formats/coco.h"
#include "formats/dota.h"
#include "formats/voc_detections.h"
#include "infer/coco_eval.h"
#include "infer/eval_plots.h"
#include "infer/eval_report.h"

namespace graspkit::infer {
namespace {

constexpr std::array<std::pair<Metric, const char*>, 8> kMetrics = {{{Metric::kCoco, "coco"},
                                                                     {Metric::kVoc07, "voc07"},
                                                                     {Metric::kVoc, "voc"},
                                                                     {Metric::kDota, "dota"},
                                                                     {Metric::kFScore, "fscore"},
                                                                     {Metric::kGrasp, "grasp"},
                                                                     {Metric::kPrediction, "prediction"},
                                                                     {Metric::kLatency, "latency"}}};

Status InUnitRange(const char* field, double v) {
  if (!(v >= 0 && v <= 1)) return Fail(fmt::format("EvalOptions.{} = {} is outside [0, 1]", field, v));
  return {};
}

bool IsTask1Name(const std::filesystem::path& p) {
  return p.filename().string().rfind("Task1_", 0) == 0 && LowerExtension(p) == ".txt";
}

// A DOTA Task1 file, or a folder holding some.
bool IsTask1(const std::filesystem::path& path) {
  if (IsTask1Name(path)) return true;
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return false;
  for (const auto& entry : std::filesystem::directory_iterator(path, ec))
    if (IsTask1Name(entry.path())) return true;
  return false;
}

// Whether the JSON file's first non-blank character opens an object (read from its start only).
bool JsonFileIsObject(const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) return false;
  int c;
  while ((c = std::fgetc(f)) != EOF && std::isspace(c)) {
  }
  std::fclose(f);
  return c == '{';
}

}  // namespace

Result<EvalSet> ReadEvalSet(const EvalOptions& options, EvalInputs& in, Report& report) {
  formats::ReadOptions read;
  read.class_names = options.class_names;
  read.lenient = options.lenient;
  read.voc_offset = options.voc_offset;
  read.format = options.truth_format;
  GRASPKIT_TRY(in.truth, formats::Read(options.truth, read, report));
  EvalSetOptions set_options;
  set_options.detections_path = options.detections.string();
  set_options.lenient = options.lenient;
  set_options.detection_area = options.detection_area;
  if (options.metric == Metric::kGrasp) {
    // The rectangle metric is class-agnostic, and predicted-grasp files carry no scores
    // (an image's first grasp is then its top-1).
    set_options.class_agnostic = true;
    set_options.unscored = 1.0;
  }
  // Detection files that name images and classes by the truth's ids or stems are read
  // against the truth, into the compact table (no Object per detection): a COCO results
  // list beside COCO truth, DOTA Task1_<class>.txt files, VOC per-class files.
  Result<formats::Format> truth_format =
      options.truth_format ? Result<formats::Format>(*options.truth_format) : formats::Detect(options.truth);
  const bool coco_truth = truth_format && *truth_format == formats::Format::kCoco;
  // A COCO results list is a JSON array; a JSON object is a whole COCO dataset whose
  // annotations carry scores (several tools export detections so), read as a dataset.
  const bool results_list = !options.detections_format && coco_truth &&
                            LowerExtension(options.detections) == ".json" && !JsonFileIsObject(options.detections);
  bool table_read = false;
  if (results_list) {
    GRASPKIT_TRY(in.table, formats::ReadCocoDetections(options.detections, in.truth, read, report));
    table_read = true;
  } else if (!options.detections_format && IsTask1(options.detections)) {
    GRASPKIT_TRY(in.table, formats::ReadDotaTask1(options.detections, in.truth, read, report));
    table_read = true;
  } else if (!options.detections_format && formats::LooksLikeVocDetections(options.detections, in.truth)) {
    GRASPKIT_TRY(in.table, formats::ReadVocDetections(options.detections, in.truth, read, report));
    table_read = true;
  }
  if (in.table.size() > 0) return BuildEvalSet(in.truth, in.table, set_options, report);
  if (table_read) return Fail("no detections", options.detections);
  read.format = options.detections_format;
  // Detections name their classes like the truth does (YOLO class indices).
  if (read.class_names.empty())
    for (const Category& c : in.truth.categories) read.class_names.push_back(c.name);
  GRASPKIT_TRY(in.detections, formats::Read(options.detections, read, report));
  if (in.detections.ObjectCount() == 0) return Fail("no detections", options.detections);
  return BuildEvalSet(in.truth, in.detections, set_options, report);
}

const char* MetricName(Metric metric) {
  for (const auto& [m, name] : kMetrics)
    if (m == metric) return name;
  return "unknown";
}

Result<Metric> ParseMetric(const std::string& name) {
  for (const auto& [m, n] : kMetrics)
    if (name == n) return m;
  return Fail(fmt::format("unknown metric '{}' (coco, voc07, voc, dota, fscore, grasp, prediction, latency)", name));
}

Result<IouType> ParseIouType(const std::string& name) {
  for (IouType t : {IouType::kBbox, IouType::kSegm, IouType::kRbox, IouType::kPolygon, IouType::kKeypoints})
    if (name == IouTypeName(t)) return t;
  return Fail(fmt::format("unknown IoU type '{}' (bbox, segm, rbox, polygon, keypoints)", name));
}

Status EvalOptions::Validate() const {
  if (iou) GRASPKIT_RETURN_IF_ERROR(InUnitRange("iou", *iou));
  GRASPKIT_RETURN_IF_ERROR(InUnitRange("confidence", confidence));
  if (!(beta > 0)) return Fail(fmt::format("EvalOptions.beta = {} must be > 0", beta));
  if (!(max_angle_deg >= 0 && max_angle_deg <= 90))
    return Fail(fmt::format("EvalOptions.max_angle_deg = {} is outside [0, 90]", max_angle_deg));
  if (threads < 0) return Fail(fmt::format("EvalOptions.threads = {} must be >= 0", threads));
  if (!(cm_per_px >= 0)) return Fail(fmt::format("EvalOptions.cm_per_px = {} must be >= 0", cm_per_px));
  if (metric == Metric::kCoco && iou)
    return Fail("EvalOptions.iou is set for metric coco, which always uses 0.50:0.05:0.95");
  if (per_image_iou) {
    if (metric != Metric::kCoco) return Fail("EvalOptions.per_image_iou is for metric coco");
    bool found = false;
    for (double t : CocoIouThresholds()) found |= std::abs(t - *per_image_iou) < 1e-9;
    if (!found) {
      return Fail(fmt::format("EvalOptions.per_image_iou = {} is not one of COCOeval's thresholds 0.50:0.05:0.95",
                              *per_image_iou));
    }
  }
  if (metric != Metric::kLatency && truth.empty()) return Fail("EvalOptions.truth is empty (--gt is required)");
  if (detections.empty()) return Fail("EvalOptions.detections is empty (--det is required)");
  if (!plots.empty() && (metric == Metric::kGrasp || metric == Metric::kPrediction || metric == Metric::kLatency))
    return Fail(fmt::format("EvalOptions.plots is set for metric {}, which has no plots (coco, voc07, voc, dota, fscore)",
                            MetricName(metric)));
  if (iou_type == IouType::kKeypoints && metric != Metric::kCoco)
    return Fail("EvalOptions.iou_type = keypoints is for metric coco (OKS)");
  for (double s : kpt_sigmas)
    if (!(s > 0)) return Fail(fmt::format("EvalOptions.kpt_sigmas: {} must be > 0", s));
  if (metric == Metric::kFScore && iou_type == IouType::kSegm)
    return Fail("EvalOptions.iou_type = segm is not supported for fscore (bbox, rbox, polygon)");
  return {};
}

Result<std::vector<AreaRange>> ParseAreaRanges(const std::string& text) {
  std::vector<AreaRange> ranges;
  if (text.empty()) return ranges;
  for (size_t at = 0; at <= text.size();) {
    size_t end = text.find(',', at);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(at, end - at);
    at = end + 1;
    const size_t c1 = item.find(':'), c2 = c1 == std::string::npos ? c1 : item.find(':', c1 + 1);
    if (c2 == std::string::npos || c1 == 0) {
      return Fail(fmt::format("--area-ranges: '{}' is not name:min:max (square pixels)", item));
    }
    AreaRange r;
    r.name = item.substr(0, c1);
    const std::string lo = item.substr(c1 + 1, c2 - c1 - 1), hi = item.substr(c2 + 1);
    char* rest = nullptr;
    r.min_px2 = std::strtod(lo.c_str(), &rest);
    if (lo.empty() || *rest) return Fail(fmt::format("--area-ranges: '{}': min '{}' is not a number", item, lo));
    r.max_px2 = hi == "inf" ? 1e10 : std::strtod(hi.c_str(), &rest);
    if (hi.empty() || (hi != "inf" && *rest)) {
      return Fail(fmt::format("--area-ranges: '{}': max '{}' is not a number (or inf)", item, hi));
    }
    if (!(r.min_px2 >= 0 && r.min_px2 <= r.max_px2) || !std::isfinite(r.max_px2)) {
      return Fail(fmt::format("--area-ranges: '{}': needs 0 <= min <= max", item));
    }
    for (const AreaRange& other : ranges) {
      if (other.name == r.name) return Fail(fmt::format("--area-ranges: '{}' named twice", r.name));
    }
    ranges.push_back(r);
  }
  return ranges;
}

namespace {

// The area-range rows: in each group's evaluation the custom ranges sit in the three ranged
// slots; the rows are that slot's AP and AR100.
void ReportAreaRanges(const std::vector<AreaRange>& ranges, const std::vector<CocoEvaluation>& groups,
                      Report& report) {
  auto& rows = report.figures()["area_ranges"] = nlohmann::ordered_json::array();
  report.text() += fmt::format("\n{:<16} {:>12} {:>12} {:>8} {:>8}\n", "area range", "min px2", "max px2", "AP", "AR100");
  for (size_t first = 0, group = 0; first < ranges.size() && group < groups.size(); first += 3, ++group) {
    const CocoEvaluation& e = groups[group];
    for (int s = 0; s < 3 && first + s < ranges.size(); ++s) {
      const AreaRange& r = ranges[first + s];
      rows.push_back({{"name", r.name}, {"min_px2", r.min_px2}, {"max_px2", r.max_px2}, {"AP", e.stats[3 + s]},
                      {"AR100", e.stats[9 + s]}});
      report.text() += fmt::format("{:<16} {:>12g} {:>12g} {:>8.4f} {:>8.4f}\n", r.name, r.min_px2, r.max_px2,
                                   e.stats[3 + s], e.stats[9 + s]);
    }
  }
}

// Per image at one IoU threshold: what error analysis and the report page read.
void ReportPerImage(const std::vector<CocoImageName>& images, const CocoEvaluation& e, double iou, Report& report) {
  const auto thresholds = CocoIouThresholds();
  int t = 0;
  for (int k = 0; k < kCocoIouThresholds; ++k) {
    if (std::abs(thresholds[k] - iou) < std::abs(thresholds[t] - iou)) t = k;
  }
  auto& rows = report.figures()["per_image"] = nlohmann::ordered_json::object();
  rows["iou"] = thresholds[t];
  rows["images"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < images.size() && i < e.images.size(); ++i) {
    const CocoImageCounts& c = e.images[i];
    nlohmann::ordered_json row;
    row["image"] = images[i].path;
    if (images[i].id) row["image_id"] = *images[i].id;
    row["true_positives"] = c.true_positives[t];
    row["false_positives"] = c.false_positives[t];
    row["missed"] = c.truths - c.true_positives[t];
    row["truths"] = c.truths;
    rows["images"].push_back(std::move(row));
  }
}

}  // namespace

VocOptions VocOptionsOf(const EvalOptions& options) {
  VocOptions voc;
  voc.iou_threshold = options.iou.value_or(0.5);
  voc.test = options.iou_test.value_or(IouTest::kGreater);
  voc.ties = options.ties;
  voc.mode = options.metric == Metric::kVoc ? ApMode::kAllPoint : ApMode::kElevenPoint;
  voc.overlap = options.metric == Metric::kDota ? Overlap::kDotaPolygon : Overlap::kBox;
  return voc;
}

FScoreOptions FScoreOptionsOf(const EvalOptions& options) {
  return FScoreOptions{options.iou_type, options.iou.value_or(0.5), options.confidence, options.beta};
}

GraspOptions GraspOptionsOf(const EvalOptions& options) {
  return GraspOptions{options.max_angle_deg, options.iou.value_or(0.25)};
}

CocoParams CocoParamsOf(const EvalOptions& options) {
  return options.iou_type == IouType::kKeypoints ? CocoKeypointParams() : CocoParams{};
}

CocoParams CocoAreaRangeParams(const EvalOptions& options, size_t group) {
  CocoParams params = CocoParamsOf(options);
  const std::vector<AreaRange>& ranges = options.area_ranges;
  for (size_t s = 0; s < 3; ++s) {
    const size_t k = group * 3 + s;
    params.ranges[1 + s] = k < ranges.size() ? std::array<double, 2>{ranges[k].min_px2, ranges[k].max_px2}
                                             : std::array<double, 2>{1, 0};  // holds nothing
  }
  return params;
}

void ReportCocoRun(const EvalOptions& options, const CocoEvaluation& main,
                   const std::vector<CocoEvaluation>& range_groups, const std::vector<CocoImageName>& images,
                   Report& report) {
  ReportCoco(main, report, options.iou_type == IouType::kKeypoints);
  if (!options.area_ranges.empty()) ReportAreaRanges(options.area_ranges, range_groups, report);
  if (options.per_image_iou) ReportPerImage(images, main, *options.per_image_iou, report);
}

Status Evaluate(const EvalOptions& options, Report& report, EvalPlots* plots_out) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  std::optional<tbb::global_control> thread_limit;
  if (options.threads > 0) thread_limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(options.threads));
  if (options.metric == Metric::kLatency) {
    GRASPKIT_TRY(LatencyEvaluation e, EvaluateLatency(options.detections));
    ReportLatency(e, report);
    return {};
  }
  if (options.metric == Metric::kPrediction) {
    GRASPKIT_TRY(auto truth, ReadGraspPointSequences(options.truth));
    GRASPKIT_TRY(auto predicted, ReadGraspPointSequences(options.detections));
    GRASPKIT_TRY(PredictionEvaluation e,
                 EvaluatePredictions(truth, predicted, options.detections.string(),
                                     PredictionOptions{options.cm_per_px, options.lenient}, report));
    ReportPredictions(e, options.cm_per_px, report);
    return {};
  }
  EvalInputs inputs;
  GRASPKIT_TRY(EvalSet set, ReadEvalSet(options, inputs, report));
  return EvaluateSet(options, set, report, plots_out);
}

Status EvaluateSet(const EvalOptions& options, const EvalSet& set, Report& report, EvalPlots* plots_out) {
  EvalPlots plots;
  switch (options.metric) {
    case Metric::kCoco: {
      GRASPKIT_TRY(std::unique_ptr<IouModel> model, MakeIouModel(set, options.iou_type, options.kpt_sigmas));
      CocoEvaluation e = EvaluateCoco(set, *model, CocoParamsOf(options));
      std::vector<CocoEvaluation> range_groups;
      for (size_t group = 0; group * 3 < options.area_ranges.size(); ++group)
        range_groups.push_back(EvaluateCoco(set, *model, CocoAreaRangeParams(options, group)));
      std::vector<CocoImageName> images;
      if (options.per_image_iou)
        for (const Sample* sample : set.images) images.push_back({sample->image_path, sample->source_id});
      ReportCocoRun(options, e, range_groups, images, report);
      const auto recall = CocoRecallPoints();
      for (const CocoClassFigures& c : e.classes) {
        if (c.ap50 < 0) continue;  // no truths
        PrCurve curve{c.name, std::vector<double>(recall.begin(), recall.end()),
                      std::vector<double>(c.precision50.begin(), c.precision50.end()),
                      fmt::format("AP50 {:.4f}  AP {:.4f}", c.ap50, c.ap)};
        plots.emplace_back("pr_" + SafeStem(c.name), PrPlot(curve, c.name + ": IoU 0.50, 101-point (coco)"));
      }
      break;
    }
    case Metric::kVoc07:
    case Metric::kVoc:
    case Metric::kDota: {
      const VocOptions voc = VocOptionsOf(options);
      VocEvaluation e = EvaluateVoc(set, voc);
      ReportVoc(e, MetricName(options.metric), report);
      for (const VocClassResult& c : e.classes)
        plots.emplace_back("pr_" + SafeStem(c.name),
                           PrPlot(PrCurve{c.name, c.recall, c.precision, fmt::format("AP {:.4f}", c.ap)},
                                  fmt::format("{}: IoU {} ({})", c.name, voc.iou_threshold, MetricName(options.metric))));
      break;
    }
    case Metric::kFScore: {
      FScoreEvaluation e = EvaluateFScore(set, FScoreOptionsOf(options));
      ReportFScore(e, set.classes, report);
      std::vector<std::string> labels = set.classes;
      labels.push_back("background");
      plots.emplace_back("confusion", ConfusionPlot(labels, e.confusion));
      break;
    }
    case Metric::kGrasp:
      ReportGrasps(EvaluateGrasps(set, GraspOptionsOf(options)), report);
      return {};
    default: return Fail("unreachable metric");
  }
  if (plots_out) *plots_out = plots;
  if (options.plots.empty()) return {};
  GRASPKIT_RETURN_IF_ERROR(WritePlots(options.plots, options.overwrite, plots));
  report.Count("plots written to " + options.plots.string() + " (SVG and PNG each)", int64_t(plots.size()));
  return {};
}

}  // namespace graspkit::infer
