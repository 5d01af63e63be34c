// SPDX-License-Identifier: MIT
#include "report/dataset_page.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/draw.h"
#include "core/json_text.h"
#include "core/progress.h"
#include "formats/convert.h"
#include "report/charts.h"
#include "report/html_page.h"
#include "report/thumbnails.h"

namespace graspkit::report {
namespace {

using nlohmann::ordered_json;

constexpr size_t kMaxFindingRows = 200;

// Up to `n` sample indices spread evenly over the dataset, first and last included.
std::vector<size_t> EvenSample(size_t total, size_t n) {
  std::vector<size_t> out;
  if (total == 0 || n == 0) return out;
  if (n >= total) {
    for (size_t i = 0; i < total; ++i) out.push_back(i);
    return out;
  }
  for (size_t k = 0; k < n; ++k) out.push_back(n == 1 ? 0 : k * (total - 1) / (n - 1));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Draws `indices` of `dataset` (labels as graspkit draw draws them) as pictures.
std::vector<HtmlPage::Picture> Draw(const Dataset& dataset, const std::vector<size_t>& indices,
                                    const std::vector<std::string>& captions, const std::string& id_prefix,
                                    const PageOptions& options, ProgressBar& bar, std::atomic<int64_t>& missing) {
  std::vector<HtmlPage::Picture> pictures(indices.size());
  annotate::DrawOptions draw;
  tbb::parallel_for(size_t(0), indices.size(), [&](size_t k) {
    const Sample& s = dataset.samples[indices[k]];
    bool absent = false;
    cv::Mat image = annotate::LoadSampleImage(dataset, s, absent);
    missing += absent;
    Report ignored;
    annotate::DrawSample(image, dataset, s, nullptr, draw, ignored);
    pictures[k] = Thumbnail(image, options.thumb_px, options.jpeg_quality, captions[k]);
    pictures[k].id = fmt::format("{}-{}", id_prefix, k);
    bar.Tick();
  });
  return pictures;
}

void AddClassCharts(const ordered_json& info, const annotate::LintOptions& lint, HtmlPage& page) {
  std::vector<Bar> classes;
  for (const auto& c : info["classes"]) {
    const int64_t objects = c["objects"].get<int64_t>();
    classes.push_back({c["name"].get<std::string>(), double(objects), lint.min_instances > 0 && objects < lint.min_instances});
  }
  std::vector<Bar> per_image;
  for (const auto& [n, images] : info["objects_per_image"].items())
    per_image.push_back({n + (n == "1" ? " object" : " objects"), images.get<double>(), false});
  page.Raw("<div class=\"wide\">\n");
  page.Svg(BarChart("objects per class", classes, "", lint.min_instances > 0 ? lint.min_instances : 0,
                    lint.min_instances > 0 ? fmt::format("min {}", lint.min_instances) : "")
               .ToSvg(),
           lint.min_instances > 0 ? fmt::format("classes with fewer than {} objects in red (lint's rare-class check)",
                                                lint.min_instances)
                                  : "",
           "class-counts");
  page.Svg(BarChart("images by number of objects", per_image).ToSvg(), "", "objects-per-image");
  page.Raw("</div>\n");
}

std::vector<std::vector<std::string>> KeyValueRows(const ordered_json& object, const std::string& key_name,
                                                   const std::string& value_name) {
  std::vector<std::vector<std::string>> rows = {{key_name, value_name}};
  for (const auto& [k, v] : object.items()) rows.push_back({k, JsonText(v)});
  return rows;
}

}  // namespace

Status WriteDatasetPage(const DatasetPageInputs& in, const PageOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  ThreadLimit thread_limit(options.threads);
  Report info;
  GRASPKIT_TRY(const Dataset dataset, formats::Read(in.path, in.read, info));
  formats::Describe(dataset, info);
  annotate::LintOptions lint_options = in.lint;
  lint_options.format = in.read.format;
  lint_options.class_names = in.read.class_names;
  lint_options.voc_offset = in.read.voc_offset;
  GRASPKIT_TRY(const annotate::LintResult lint, annotate::Lint(in.path, lint_options));
  Report lint_report;
  annotate::DescribeLint(lint, lint_report);
  const ordered_json& fi = info.figures();
  const ordered_json& fl = lint_report.figures();

  HtmlPage page(options.title.empty() ? "Dataset: " + in.path.filename().string() : options.title, options.command);
  page.Section("Summary", "summary");
  page.Tiles({{"samples", "info.samples", fi["samples"], ""},
              {"objects", "info.objects", fi["objects"], ""},
              {"classes", "info.classes.length", ordered_json(fi["classes"].size()), ""},
              {"errors", "lint.errors", fl["errors"], "lint"},
              {"warnings", "lint.warnings", fl["warnings"], "lint"},
              {"fixable", "lint.fixable", fl["fixable"], "lint --fix repairs"}});
  page.Raw("<pre class=\"table\">" + EscapeHtml(info.text()) + "</pre>\n");
  page.Section("Classes", "classes");
  AddClassCharts(fi, lint_options, page);
  page.Raw("<div class=\"wide\">\n<div>");
  page.Table(KeyValueRows(fi["image_sizes"], "image size", "images"), "image-sizes");
  page.Table(KeyValueRows(fi["splits"], "split", "images"), "splits");
  page.Raw("</div><div>");
  page.Table(KeyValueRows(fi["geometry"], "geometry", "objects"), "geometry");
  page.Table(KeyValueRows(fi["flags"], "flag", "objects"), "flags");
  page.Raw("</div>\n</div>\n");

  // Pictures: the images the findings concern first, then an even sample of the rest.
  std::map<std::string, size_t> by_stem;
  for (size_t i = 0; i < dataset.samples.size(); ++i) by_stem.emplace(dataset.samples[i].Stem(), i);
  std::vector<size_t> finding_images;
  std::vector<std::string> finding_captions;
  std::set<size_t> taken;
  for (const annotate::Finding& f : lint.findings) {
    const auto it = by_stem.find(PortableStem(f.file));
    if (it == by_stem.end() || finding_images.size() * 2 >= size_t(options.max_images)) continue;
    if (!taken.insert(it->second).second) continue;
    finding_images.push_back(it->second);
    finding_captions.push_back(annotate::ToText(f));
  }
  std::vector<size_t> grid;
  std::vector<std::string> grid_captions;
  for (size_t i : EvenSample(dataset.samples.size(), size_t(options.max_images) - finding_images.size())) {
    grid.push_back(i);
    grid_captions.push_back(fmt::format("{} ({} objects)", dataset.samples[i].image_path, dataset.samples[i].objects.size()));
  }
  std::atomic<int64_t> missing{0};
  std::vector<HtmlPage::Picture> finding_pictures, grid_pictures;
  {
    ProgressBar bar("pictures", int64_t(finding_images.size() + grid.size()), options.progress);
    finding_pictures = Draw(dataset, finding_images, finding_captions, "finding", options, bar, missing);
    grid_pictures = Draw(dataset, grid, grid_captions, "sample", options, bar, missing);
  }

  page.Section("Findings", "findings");
  if (lint.findings.empty()) {
    page.Paragraph("lint found nothing to report.");
  } else {
    std::vector<std::vector<std::string>> rows = {{"severity", "code", "file", "where", "message", "fixable"}};
    for (size_t i = 0; i < lint.findings.size() && i < kMaxFindingRows; ++i) {
      const annotate::Finding& f = lint.findings[i];
      rows.push_back({annotate::SeverityName(f.severity), f.code, f.file, f.where, f.message, f.fixable ? "yes" : ""});
    }
    page.Table(rows, "findings-table");
    if (lint.findings.size() > kMaxFindingRows)
      page.Paragraph(fmt::format("the first {} of {} findings; graspkit lint lists them all", kMaxFindingRows,
                                 lint.findings.size()), "muted");
    page.Pictures(finding_pictures);
  }
  page.Section("Images", "images");
  page.Paragraph(fmt::format("{} of the {} images, spread evenly over the dataset, labels drawn as graspkit draw "
                             "draws them.", grid_pictures.size(), dataset.samples.size()), "muted");
  page.Pictures(grid_pictures);
  page.Section("All figures", "figures");
  page.Paragraph("What graspkit info --json and graspkit lint --json print under \"result\".", "muted");
  page.FigureTables(fi, "info");
  page.FigureTables(fl, "lint");
  GRASPKIT_RETURN_IF_ERROR(page.Write(options.out, options.overwrite));

  report.figures()["page"] = options.out.string();
  report.figures()["info"] = fi;
  report.figures()["lint"] = fl;
  for (const auto& [what, n] : info.counts()) report.Count(what, n);
  for (const std::string& w : info.warnings()) report.Warn(w);
  report.Count("pictures drawn", int64_t(finding_pictures.size() + grid_pictures.size()));
  report.Count("images missing (drawn on a blank canvas)", missing);
  return {};
}

}  // namespace graspkit::report
