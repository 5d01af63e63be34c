// SPDX-License-Identifier: MIT
#include "annotate/draw.h"

#include <atomic>
#include <fstream>
#include <map>
#include <set>
#include <unordered_map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/contact_sheet.h"
#include "annotate/detection_match.h"
#include "annotate/render.h"
#include "core/image_codecs.h"
#include "formats/coco.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

// A COCO results file is a JSON list.
bool LooksLikeResultsList(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '[';
  return false;
}

bool Shown(const Dataset& truth, const Object& o, const std::set<std::string>& only) {
  return only.empty() || only.count(truth.CategoryName(o.category_id));
}

}  // namespace

Result<std::vector<Sample>> ReadDetectionsFor(const Dataset& truth, const DrawOptions& options, Report& report) {
  formats::ReadOptions read;
  read.format = options.detections_format;
  Dataset found;
  if (!options.detections_format && LooksLikeResultsList(options.detections)) {
    GRASPKIT_TRY(found, formats::ReadCocoResults(options.detections, truth, read, report));
  } else {
    GRASPKIT_TRY(found, formats::Read(options.detections, read, report));
  }
  std::unordered_map<std::string, size_t> by_stem;
  for (size_t i = 0; i < truth.samples.size(); ++i) by_stem.emplace(truth.samples[i].Stem(), i);
  std::vector<Sample> out(truth.samples.size());
  int64_t unknown_images = 0, unknown_classes = 0;
  std::unordered_map<int, int> truth_id;  // detection category id -> the truth's, -1 when it has none
  for (Sample& s : found.samples) {  // moved, not copied: a results file can hold 500,000
    auto it = by_stem.find(s.Stem());
    if (it == by_stem.end()) {
      unknown_images += s.objects.empty() ? 0 : 1;
      continue;
    }
    std::vector<Object>& into = out[it->second].objects;
    into.reserve(into.size() + s.objects.size());
    for (Object& o : s.objects) {
      auto [entry, fresh] = truth_id.try_emplace(o.category_id, -1);
      if (fresh) {
        const Category* c = truth.FindCategory(found.CategoryName(o.category_id));
        entry->second = c ? c->id : -1;
      }
      if (entry->second < 0) {
        ++unknown_classes;
        continue;
      }
      o.category_id = entry->second;
      into.push_back(std::move(o));
    }
  }
  report.Count("detection images not in the ground truth (not drawn)", unknown_images);
  report.Count("detections of classes the ground truth does not have (not drawn)", unknown_classes);
  return out;
}

// OpenCV applies the EXIF orientation; when the labels match the stored pixels instead,
// the image is read unturned.
cv::Mat LoadSampleImage(const Dataset& dataset, const Sample& s, bool& missing) {
  cv::Mat image;
  const fs::path file = dataset.root / s.image_path;
  if (!s.image_path.empty()) image = ReadImage(file.string(), cv::IMREAD_COLOR);
  if (image.empty() && !s.embedded_image.empty()) {
    const cv::Mat bytes(1, static_cast<int>(s.embedded_image.size()), CV_8U, const_cast<char*>(s.embedded_image.data()));
    image = DecodeImage(bytes, cv::IMREAD_COLOR);
  }
  if (!image.empty() && s.width > 0 && s.height > 0 && (image.cols != s.width || image.rows != s.height) &&
      image.cols == s.height && image.rows == s.width)
    image = ReadImage(file.string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  missing = image.empty();
  if (missing)
    image = cv::Mat(std::max(s.height, 64), std::max(s.width, 64), CV_8UC3, cv::Scalar(40, 40, 40));
  return image;
}

Status DrawOptions::Validate() const {
  if (!(iou > 0 && iou <= 1)) return Fail(fmt::format("draw options: iou = {} must be in (0, 1]", iou));
  if (!(min_score >= 0 && min_score <= 1))
    return Fail(fmt::format("draw options: min_score = {} must be in [0, 1]", min_score));
  if (sheet < 0) return Fail(fmt::format("draw options: sheet = {} must be >= 0 (0 = one picture per image)", sheet));
  if (tile_px < 32) return Fail(fmt::format("draw options: tile_px = {} must be >= 32", tile_px));
  if (ext != ".png" && ext != ".jpg") return Fail("draw options: ext = '" + ext + "' must be .png or .jpg");
  return {};
}

void DrawSample(cv::Mat& image, const Dataset& truth, const Sample& sample, const Sample* detections,
                const DrawOptions& options, Report& report) {
  const RenderStyle solid = StyleFor(image);
  RenderStyle dashed = solid;
  dashed.line = RenderStyle::Line::kDashed;
  dashed.fill_alpha = 0;
  const std::set<std::string> only(options.only_classes.begin(), options.only_classes.end());
  std::map<int, int> class_index;
  for (size_t c = 0; c < truth.categories.size(); ++c) class_index[truth.categories[c].id] = static_cast<int>(c);
  auto colour = [&](const Object& o) {
    auto it = class_index.find(o.category_id);
    return ClassColour(it == class_index.end() ? static_cast<int>(class_index.size()) : it->second);
  };
  std::vector<Object> shown;
  if (detections)
    for (const Object& o : detections->objects)
      if (o.score.value_or(1) >= options.min_score && Shown(truth, o, only)) shown.push_back(o);
  const DetectionMatch match =
      MatchDetections(sample.objects, shown, options.iou, image.cols, image.rows);
  int64_t missed = 0, false_positives = 0, matched = 0;
  for (size_t t = 0; t < sample.objects.size(); ++t) {
    const Object& o = sample.objects[t];
    if (!Shown(truth, o, only)) continue;
    std::string label = truth.CategoryName(o.category_id);
    if (detections && match.detection_of_truth[t] < 0) {
      label = "MISSED " + label;
      ++missed;
    }
    RenderObject(image, o, colour(o), solid, label);
  }
  for (size_t d = 0; d < shown.size(); ++d) {
    const Object& o = shown[d];
    std::string label = truth.CategoryName(o.category_id);
    if (o.score) label += fmt::format(" {:.2f}", *o.score);
    if (match.truth_of_detection[d] < 0) {
      label = "FP " + label;
      ++false_positives;
    } else {
      ++matched;
    }
    RenderObject(image, o, colour(o), dashed, label);
  }
  if (detections) RenderLegend(image, solid);
  report.Count("detections matched to ground truth", matched);
  report.Count("false positives (no ground truth of the class at the IoU)", false_positives);
  report.Count("ground truth objects missed", missed);
}

Status Draw(const fs::path& path, const formats::ReadOptions& read, const DrawOptions& options, const fs::path& out,
            Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  Report read_report;
  GRASPKIT_TRY(const Dataset truth, formats::Read(path, read, read_report));
  report.Merge(read_report);
  std::vector<Sample> detections;
  if (!options.detections.empty()) {
    GRASPKIT_TRY(detections, ReadDetectionsFor(truth, options, report));
  }
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, options.overwrite));
  GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());

  const size_t n = truth.samples.size();
  std::vector<Report> reports(n);
  std::atomic<int64_t> missing{0};
  auto render = [&](size_t i) {
    bool absent = false;
    cv::Mat image = LoadSampleImage(truth, truth.samples[i], absent);
    if (absent) ++missing;
    DrawSample(image, truth, truth.samples[i], detections.empty() ? nullptr : &detections[i], options, reports[i]);
    return image;
  };
  std::vector<Status> written(n);
  if (options.sheet == 0) {
    std::set<std::string> names;
    std::vector<std::string> file_of(n);
    for (size_t i = 0; i < n; ++i) {
      std::string name = truth.samples[i].Stem();
      for (int k = 2; !names.insert(name).second; ++k) name = truth.samples[i].Stem() + "_" + std::to_string(k);
      file_of[i] = name + options.ext;
    }
    tbb::parallel_for(size_t{0}, n, [&](size_t i) {
      const fs::path file = output.staging() / file_of[i];
      written[i] = WriteImage(file.string(), render(i)) ? Status{} : Fail("cannot write picture", file);
    });
  } else {
    const size_t per = static_cast<size_t>(options.sheet);
    for (size_t first = 0, page = 1; first < n; first += per, ++page) {
      const size_t count = std::min(per, n - first);
      std::vector<cv::Mat> tiles(count);
      std::vector<std::string> captions(count);
      tbb::parallel_for(size_t{0}, count, [&](size_t k) {
        tiles[k] = FitIntoSquare(render(first + k), options.tile_px);
        captions[k] = truth.samples[first + k].Stem();
      });
      const fs::path file = output.staging() / fmt::format("sheet_{:04}{}", page, options.ext);
      written[first] = WriteImage(file.string(), ContactSheet(tiles, captions, options.tile_px))
                           ? Status{}
                           : Fail("cannot write contact sheet", file);
    }
  }
  for (const Status& s : written)
    if (!s) return s;
  GRASPKIT_RETURN_IF_ERROR(output.Commit());
  for (const Report& r : reports) report.Merge(r);
  report.Count("images missing (drawn on a blank canvas)", missing.load());
  report.Count(options.sheet ? "images drawn on contact sheets" : "pictures written", static_cast<int64_t>(n));
  report.figures()["output"] = out.string();
  return {};
}

}  // namespace graspkit::annotate
