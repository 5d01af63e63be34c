// SPDX-License-Identifier: MIT
#include "report/eval_page.h"

#include <algorithm>
#include <atomic>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/detection_match.h"
#include "annotate/draw.h"
#include "core/json_text.h"
#include "core/progress.h"
#include "report/charts.h"
#include "report/figure_tiles.h"
#include "report/thumbnails.h"

namespace graspkit::report {
namespace {

using nlohmann::ordered_json;

constexpr infer::Rgb kTrue{44, 160, 44}, kFalse{214, 39, 40};

// Per image: how the drawing's matching judged the detections scoring at least min_score,
// and the scores of all detections, matched or not.
struct ImageOutcome {
  size_t sample = 0;
  int missed = 0, false_positives = 0, matched = 0;
};

struct Matching {
  std::vector<ImageOutcome> images;
  std::vector<double> true_scores, false_scores;
};

Matching MatchAll(const Dataset& truth, const std::vector<Sample>& detections, double iou, double min_score) {
  Matching m;
  m.images.resize(truth.samples.size());
  std::vector<std::vector<double>> true_scores(truth.samples.size()), false_scores(truth.samples.size());
  tbb::parallel_for(size_t(0), truth.samples.size(), [&](size_t i) {
    const Sample& s = truth.samples[i];
    const std::vector<Object>& all = detections[i].objects;
    const annotate::DetectionMatch every = annotate::MatchDetections(s.objects, all, iou, s.width, s.height);
    for (size_t d = 0; d < all.size(); ++d)
      (every.truth_of_detection[d] >= 0 ? true_scores[i] : false_scores[i]).push_back(all[d].score.value_or(1));
    std::vector<Object> shown;
    for (const Object& o : all)
      if (o.score.value_or(1) >= min_score) shown.push_back(o);
    const annotate::DetectionMatch match = annotate::MatchDetections(s.objects, shown, iou, s.width, s.height);
    ImageOutcome& out = m.images[i];
    out.sample = i;
    for (int t : match.detection_of_truth) out.missed += t < 0;
    for (int t : match.truth_of_detection) (t < 0 ? out.false_positives : out.matched)++;
  });
  for (size_t i = 0; i < truth.samples.size(); ++i) {
    m.true_scores.insert(m.true_scores.end(), true_scores[i].begin(), true_scores[i].end());
    m.false_scores.insert(m.false_scores.end(), false_scores[i].begin(), false_scores[i].end());
  }
  return m;
}

// The worst images first: most misses and false positives, then by name.
std::vector<ImageOutcome> Worst(const Dataset& truth, std::vector<ImageOutcome> images, int n) {
  std::stable_sort(images.begin(), images.end(), [&](const ImageOutcome& a, const ImageOutcome& b) {
    const int ea = a.missed + a.false_positives, eb = b.missed + b.false_positives;
    if (ea != eb) return ea > eb;
    return truth.samples[a.sample].image_path < truth.samples[b.sample].image_path;
  });
  images.erase(std::remove_if(images.begin(), images.end(),
                              [](const ImageOutcome& o) { return o.missed + o.false_positives == 0; }),
               images.end());
  if (images.size() > size_t(n)) images.resize(n);
  return images;
}

// Bars of one number per row of a table in the figures ("classes": AP per class).
std::vector<Bar> BarsOf(const ordered_json& rows, const std::string& label_key, const std::string& value_key,
                        const std::string& only_key = "", const std::string& only_value = "") {
  std::vector<Bar> bars;
  if (!rows.is_array()) return bars;
  for (const auto& row : rows) {
    if (!row.is_object() || !row.contains(value_key) || !row[value_key].is_number()) continue;
    if (!only_key.empty() && (!row.contains(only_key) || row[only_key] != only_value)) continue;
    const auto& label = row.contains(label_key) ? row[label_key] : ordered_json();
    bars.push_back({label.is_string() ? label.get<std::string>() : JsonText(label), row[value_key].get<double>(), false});
  }
  return bars;
}

void AddCharts(const std::string& metric, const ordered_json& f, const infer::EvalPlots* plots, HtmlPage& page) {
  std::vector<std::pair<infer::PlotCanvas, std::string>> charts;
  if (metric == "coco" || metric == "voc" || metric == "voc07" || metric == "dota") {
    const auto bars = BarsOf(f.value("classes", ordered_json()), "name", "AP");
    if (!bars.empty()) charts.emplace_back(BarChart(metric == "coco" ? "AP per class (IoU 0.50:0.95)" : "AP per class", bars), "classes[].AP");
  } else if (metric == "fscore") {
    const auto bars = BarsOf(f.value("classes", ordered_json()), "name", "f");
    if (!bars.empty()) charts.emplace_back(BarChart("F-score per class", bars), "classes[].f");
  } else if (metric == "latency") {
    const auto bars = BarsOf(f.value("rows", ordered_json()), "stage", "median_ms", "class", "all");
    if (!bars.empty()) charts.emplace_back(BarChart("median time per stage, all classes", bars, " ms"), "rows[].median_ms");
    const auto p95 = BarsOf(f.value("rows", ordered_json()), "stage", "p95_ms", "class", "all");
    if (!p95.empty()) charts.emplace_back(BarChart("95th percentile per stage, all classes", p95, " ms"), "rows[].p95_ms");
  } else if (metric == "prediction") {
    auto bars = BarsOf(f.value("rows", ordered_json()), "step", "mean_distance_px", "class", "all");
    for (Bar& b : bars) b.label = "step " + b.label;
    if (!bars.empty()) charts.emplace_back(BarChart("mean grasp point error per step ahead", bars, " px"), "rows[].mean_distance_px");
  }
  if (charts.empty() && (!plots || plots->empty())) return;
  page.Section("Charts", "charts");
  page.Raw("<div class=\"wide\">\n");
  for (const auto& [canvas, caption] : charts) page.Svg(canvas.ToSvg(), "from the figures: " + caption);
  page.Raw("</div>\n<div class=\"plots\">\n");
  if (plots)
    for (const auto& [name, canvas] : *plots) page.Svg(canvas.ToSvg(), name + " (as eval --plots draws it)", "plot-" + name);
  page.Raw("</div>\n");
}

Status AddPictures(const EvalPageInputs& in, const PageOptions& options, HtmlPage& page, Report& report) {
  Report read_report;
  auto truth = formats::Read(in.truth, in.truth_read, read_report);
  if (!truth) return Fail(truth.error());
  annotate::DrawOptions draw;
  draw.detections = in.detections;
  draw.detections_format = in.detections_format;
  draw.iou = in.iou;
  draw.min_score = in.min_score;
  auto detections = annotate::ReadDetectionsFor(*truth, draw, read_report);
  if (!detections) {
    report.Warn("no pictures: the detections cannot be drawn: " + detections.error().ToString());
    return {};
  }
  const Matching matching = MatchAll(*truth, *detections, in.iou, in.min_score);

  page.Section("Scores", "scores");
  page.Paragraph(fmt::format("Every detection's score, true where it matches a truth of its class at IoU >= {} "
                             "(one image at a time, greedy by score, as graspkit draw matches).",
                             in.iou), "muted");
  page.Raw("<div class=\"wide\">\n");
  page.Svg(Histogram("scores of true and false positives",
                     {{"true positives", kTrue, matching.true_scores}, {"false positives", kFalse, matching.false_scores}},
                     20, 0, 1, "score", HistogramScale::kShares).ToSvg(),
           "each kind's detections per score bin, as a share of that kind (the legend gives the counts)",
           "score-histogram");
  page.Raw("</div>\n");

  const std::vector<ImageOutcome> worst = Worst(*truth, matching.images, options.max_images);
  page.Section("Worst images", "worst");
  page.Paragraph(fmt::format("The {} images with the most misses and false positives among detections scoring at least "
                             "{}: ground truth at the left, detections at the right (dashed; FP: false positive, "
                             "MISSED: truth without a detection).",
                             worst.size(), in.min_score), "muted");
  std::vector<HtmlPage::Picture> pictures(worst.size());
  std::atomic<int64_t> missing{0};
  {
    ProgressBar bar("pictures", int64_t(worst.size()), options.progress);
    tbb::parallel_for(size_t(0), worst.size(), [&](size_t k) {
      const ImageOutcome& o = worst[k];
      const Sample& s = truth->samples[o.sample];
      bool absent = false;
      cv::Mat image = annotate::LoadSampleImage(*truth, s, absent);
      missing += absent;
      cv::Mat left = image.clone(), right = image;
      Report ignored;
      annotate::DrawSample(left, *truth, s, nullptr, draw, ignored);
      annotate::DrawSample(right, *truth, s, &(*detections)[o.sample], draw, ignored);
      pictures[k] = Thumbnail(SideBySide(left, right), 2 * options.thumb_px, options.jpeg_quality,
                              fmt::format("{}: {} missed, {} false positives, {} matched", s.image_path, o.missed,
                                          o.false_positives, o.matched));
      pictures[k].id = fmt::format("worst-{}", k);
      bar.Tick();
    });
  }
  page.Pictures(pictures, "pairs");
  report.Count("pictures drawn", int64_t(pictures.size()));
  report.Count("images missing (drawn on a blank canvas)", missing);
  return {};
}

bool IsDetectionMetric(const std::string& metric) {
  return metric == "coco" || metric == "voc" || metric == "voc07" || metric == "dota" || metric == "fscore" ||
         metric == "grasp";
}

}  // namespace

Status WriteEvalPage(const EvalPageInputs& in, const PageOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  if (!in.evaluation) return Fail("report eval: no evaluation given");
  if (!(in.iou > 0 && in.iou <= 1)) return Fail(fmt::format("report eval: iou = {} must be in (0, 1]", in.iou));
  if (!(in.min_score >= 0 && in.min_score <= 1))
    return Fail(fmt::format("report eval: min_score = {} must be in [0, 1]", in.min_score));
  ThreadLimit thread_limit(options.threads);
  const ordered_json& f = in.evaluation->figures();
  HtmlPage page(options.title.empty() ? "Evaluation: " + in.metric : options.title, options.command);
  page.Section("Summary", "summary");
  page.Tiles(KeyTiles(f));
  for (const std::string& w : in.evaluation->warnings()) page.Paragraph("warning: " + w, "warn");
  page.Raw("<pre class=\"table\">" + EscapeHtml(in.evaluation->text()) + "</pre>\n");
  AddCharts(in.metric, f, in.plots, page);
  if (IsDetectionMetric(in.metric) && !in.detections.empty() && options.max_images > 0)
    GRASPKIT_RETURN_IF_ERROR(AddPictures(in, options, page, report));
  page.Section("All figures", "figures");
  page.Paragraph("What graspkit eval --json prints under \"result\", every value with its JSON path.", "muted");
  page.FigureTables(f, "");
  GRASPKIT_RETURN_IF_ERROR(page.Write(options.out, options.overwrite));
  report.figures()["page"] = options.out.string();
  report.figures()["evaluation"] = f;
  return {};
}

}  // namespace graspkit::report
