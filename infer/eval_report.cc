// SPDX-License-Identifier: MIT
#include "infer/eval_report.h"

#include <cmath>

#include <fmt/format.h>

namespace graspkit::infer {
namespace {

// JSON has no NaN: an undefined figure is null.
nlohmann::ordered_json Figure(double v) { return std::isnan(v) ? nlohmann::ordered_json() : nlohmann::ordered_json(v); }

}  // namespace

void ReportCoco(const CocoEvaluation& e, Report& report, bool keypoints) {
  std::string& text = report.text();
  auto& figures = report.figures();
  figures["metric"] = "coco";
  if (keypoints) {
    const auto stats = CocoKeypointStats(e);
    text += CocoKeypointSummaryText(e);
    text += "stats:";
    for (double s : stats) text += fmt::format(" {:.10f}", s);
    for (size_t i = 0; i < stats.size(); ++i) figures["stats"][kCocoKeypointStatNames[i]] = stats[i];
    figures["stats_array"] = stats;
  } else {
    text += CocoSummaryText(e);
    text += "stats:";
    for (double s : e.stats) text += fmt::format(" {:.10f}", s);
    for (size_t i = 0; i < e.stats.size(); ++i) figures["stats"][kCocoStatNames[i]] = e.stats[i];
    figures["stats_array"] = e.stats;
  }
  text += "\n\n";
  text += fmt::format("{:<24} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7}\n", "class", "AP", "AP50", "AP75",
                      keypoints ? "AR20" : "AR100", "truths", "dets");
  figures["classes"] = nlohmann::ordered_json::array();
  for (const CocoClassFigures& c : e.classes) {
    text += fmt::format("{:<24} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.4f} {:>7} {:>7}\n", c.name, c.ap, c.ap50, c.ap75, c.ar100,
                        c.truths, c.detections);
    figures["classes"].push_back(
        {{"name", c.name}, {"AP", c.ap}, {"AP50", c.ap50}, {"AP75", c.ap75}, {"AR100", c.ar100}, {"truths", c.truths},
         {"detections", c.detections}});
  }
}

void ReportVoc(const VocEvaluation& e, const char* metric, Report& report) {
  std::string& text = report.text();
  auto& figures = report.figures();
  figures["metric"] = metric;
  figures["mAP"] = e.map;
  figures["classes"] = nlohmann::ordered_json::array();
  text += fmt::format("{:<24} {:>8} {:>6} {:>7} {:>6} {:>6}\n", "class", "AP", "npos", "dets", "TP", "FP");
  for (const VocClassResult& c : e.classes) {
    text += fmt::format("{:<24} {:>8.4f} {:>6} {:>7} {:>6} {:>6}\n", c.name, c.ap, c.npos, c.detections,
                        c.true_positives, c.false_positives);
    figures["classes"].push_back({{"name", c.name}, {"AP", Figure(c.ap)}, {"npos", c.npos}, {"detections", c.detections},
                                  {"true_positives", c.true_positives}, {"false_positives", c.false_positives}});
    if (std::isnan(c.ap)) report.Warn(fmt::format("class '{}' has no non-difficult truth: AP undefined, left out of mAP", c.name));
  }
  text += fmt::format("mAP: {:.10f}\n", e.map);
}

void ReportFScore(const FScoreEvaluation& e, const std::vector<std::string>& classes, Report& report) {
  std::string& text = report.text();
  auto& figures = report.figures();
  figures["metric"] = "fscore";
  text += fmt::format("{:<24} {:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>7}\n", "class", "TP", "FP", "FN", "precision",
                      "recall", "F", "best F", "at conf");
  auto row = [&](const FScoreCounts& c) {
    text += fmt::format("{:<24} {:>6} {:>6} {:>6} {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f} {:>7.4f}\n", c.name, c.tp, c.fp, c.fn,
                        c.precision, c.recall, c.f, c.best_f, c.best_confidence);
    return nlohmann::ordered_json{{"name", c.name},         {"tp", c.tp},         {"fp", c.fp},
                                  {"fn", c.fn},             {"precision", c.precision}, {"recall", c.recall},
                                  {"f", c.f},               {"best_f", c.best_f}, {"best_confidence", c.best_confidence}};
  };
  figures["classes"] = nlohmann::ordered_json::array();
  for (const FScoreCounts& c : e.classes) figures["classes"].push_back(row(c));
  figures["overall"] = row(e.overall);
  figures["macro_f"] = e.macro_f;
  text += fmt::format("macro F: {:.4f}\n\nconfusion (rows: truth, columns: detection; last: background)\n", e.macro_f);
  std::vector<std::string> labels = classes;
  labels.push_back("background");
  figures["confusion"] = {{"labels", labels}, {"matrix", e.confusion}};
  for (size_t t = 0; t < e.confusion.size(); ++t) {
    text += fmt::format("{:<24}", labels[t]);
    for (int n : e.confusion[t]) text += fmt::format(" {:>6}", n);
    text += "\n";
  }
}

void ReportGrasps(const GraspEvaluation& e, Report& report) {
  auto& figures = report.figures();
  figures["metric"] = "grasp";
  figures["images"] = e.images;
  figures["successes"] = e.successes;
  figures["accuracy"] = e.accuracy;
  figures["per_image"] = nlohmann::ordered_json::array();
  for (const GraspImageResult& r : e.per_image)
    figures["per_image"].push_back({{"image", r.image}, {"predicted", r.predicted}, {"success", r.success},
                                    {"best_iou", r.best_iou}, {"angle_gap_deg", r.angle_gap_deg}});
  report.text() += fmt::format("grasp success (top-1): {} of {} images, accuracy {:.4f}\n", e.successes, e.images, e.accuracy);
  report.Count("images without ground-truth grasps (not scored)", e.images_without_truth);
}

void ReportPredictions(const PredictionEvaluation& e, double cm_per_px, Report& report) {
  auto& figures = report.figures();
  std::string& text = report.text();
  figures["metric"] = "prediction";
  figures["samples"] = e.samples;
  figures["rows"] = nlohmann::ordered_json::array();
  text += fmt::format("{:<16} {:>4} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "class", "step", "points", "mean|dx|",
                      "max|dx|", "mean|dy|", "max|dy|", "mean dist", "mean ang", "max ang");
  for (const PredictionErrors& r : e.rows) {
    const std::string name = r.class_name.empty() ? "all" : r.class_name;
    const std::string step = r.step == 0 ? "all" : std::to_string(r.step);
    text += fmt::format("{:<16} {:>4} {:>6} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f}\n", name, step,
                        r.points, r.mean_dx_px, r.max_dx_px, r.mean_dy_px, r.max_dy_px, r.mean_distance_px,
                        r.mean_angle_deg, r.max_angle_deg);
    nlohmann::ordered_json row = {{"class", name},  {"step", step},  {"points", r.points},
                                  {"mean_dx_px", r.mean_dx_px},     {"max_dx_px", r.max_dx_px},
                                  {"mean_dy_px", r.mean_dy_px},     {"max_dy_px", r.max_dy_px},
                                  {"mean_distance_px", r.mean_distance_px}, {"angles", r.angles},
                                  {"mean_angle_deg", r.mean_angle_deg},     {"max_angle_deg", r.max_angle_deg}};
    if (cm_per_px > 0)
      for (const char* key : {"mean_dx", "max_dx", "mean_dy", "max_dy", "mean_distance"})
        row[std::string(key) + "_cm"] = row[std::string(key) + "_px"].get<double>() * cm_per_px;
    figures["rows"].push_back(row);
  }
  if (cm_per_px > 0) text += fmt::format("(x {} cm per pixel for centimetres)\n", cm_per_px);
}

void ReportLatency(const LatencyEvaluation& e, Report& report) {
  auto& figures = report.figures();
  std::string& text = report.text();
  figures["metric"] = "latency";
  figures["rows"] = nlohmann::ordered_json::array();
  text += fmt::format("{:<16} {:<16} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "class", "stage", "n", "min ms", "max ms",
                      "mean ms", "median ms", "p95 ms");
  for (const LatencyStats& s : e.rows) {
    const std::string name = s.class_name.empty() ? "all" : s.class_name;
    text += fmt::format("{:<16} {:<16} {:>6} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f}\n", name, s.stage, s.count, s.min_ms,
                        s.max_ms, s.mean_ms, s.median_ms, s.p95_ms);
    figures["rows"].push_back({{"class", name},        {"stage", s.stage},   {"count", s.count},
                               {"min_ms", s.min_ms},   {"max_ms", s.max_ms}, {"mean_ms", s.mean_ms},
                               {"median_ms", s.median_ms}, {"p95_ms", s.p95_ms}});
  }
}

}  // namespace graspkit::infer
