// SPDX-License-Identifier: MIT
#include "augment/cutout.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "augment/warp.h"
#include "core/files.h"
#include "core/geometry_ops.h"
#include "core/image_codecs.h"
#include "core/rle.h"

namespace graspkit::augment {

namespace {

// The photo of `sample`, or an empty image when pixels are not wanted.
Result<cv::Mat> LoadPhoto(const Dataset& dataset, const Sample& sample, CutoutPixels pixels) {
  if (pixels == CutoutPixels::kMaskOnly) return cv::Mat();
  const fs::path path = dataset.root / sample.image_path;
  std::error_code ec;
  cv::Mat photo;
  if (!sample.image_path.empty() && fs::is_regular_file(path, ec)) {
    photo = ReadImage(path.string(), cv::IMREAD_COLOR);
  } else if (!sample.embedded_image.empty()) {
    const std::vector<uint8_t> bytes(sample.embedded_image.begin(), sample.embedded_image.end());
    photo = DecodeImage(bytes, cv::IMREAD_COLOR);
  } else {
    return Fail("image not found", path);
  }
  if (photo.empty()) return Fail("cannot decode image", path);
  if ((sample.width && sample.width != photo.cols) || (sample.height && sample.height != photo.rows))
    return Fail(fmt::format("image is {}x{} but its labels say {}x{}", photo.cols, photo.rows, sample.width, sample.height), path);
  return photo;
}

// The crop rectangle: the object's extent plus the margin, inside the photo when known.
cv::Rect CropOf(const Box& extent, int margin, cv::Size limit) {
  cv::Rect r(static_cast<int>(std::floor(extent.x0)) - margin, static_cast<int>(std::floor(extent.y0)) - margin, 0, 0);
  r.width = static_cast<int>(std::ceil(extent.x1)) + margin - r.x;
  r.height = static_cast<int>(std::ceil(extent.y1)) + margin - r.y;
  if (limit.area() > 0) r &= cv::Rect(0, 0, limit.width, limit.height);
  return r;
}

}  // namespace

std::optional<Cutout> MakeCutout(const cv::Mat& photo, const Object& object, const std::string& class_name,
                                 const std::string& key, const CutoutOptions& options, Report& report) {
  const GeometryKind kind = KindOf(object.geometry);
  if (kind != GeometryKind::kPolygon && kind != GeometryKind::kMask) {
    report.Count(std::string("source objects skipped (") + KindName(kind) + ", neither polygon nor mask)");
    return std::nullopt;
  }
  if (object.iscrowd) {
    report.Count("source objects skipped (crowd regions)");
    return std::nullopt;
  }
  cv::Size limit = photo.size();
  if (kind == GeometryKind::kMask) limit = {std::get<Mask>(object.geometry).width, std::get<Mask>(object.geometry).height};
  const cv::Rect crop = CropOf(BoundingBox(object.geometry), options.margin_px, limit);
  if (crop.width <= 0 || crop.height <= 0) {
    report.Count("source objects skipped (empty or outside their image)");
    return std::nullopt;
  }

  Cutout cut;
  cut.key = key;
  cut.category_id = object.category_id;
  cut.class_name = class_name;
  cut.origin = crop.tl();
  cut.object = WarpObject(object, Warp::Make(Translation(-crop.x, -crop.y), crop.size()), {}, report).object;
  cut.mask = kind == GeometryKind::kPolygon
                 ? rle::Decode(rle::FromPolygon(std::get<Polygon>(cut.object.geometry), crop.height, crop.width))
                 : rle::Decode(std::get<Mask>(cut.object.geometry));
  const cv::Moments m = cv::moments(cut.mask, /*binaryImage=*/true);
  cut.area_px = m.m00;
  if (cut.area_px < std::max(1.0, options.min_area_px)) {
    report.Count("source objects skipped (smaller than min_area_px)");
    return std::nullopt;
  }
  // Moments count pixel (i, j) at (i, j); its centre is at (i + 0.5, j + 0.5).
  cut.centroid = {m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5};
  if (!photo.empty()) {
    cut.image = photo(crop).clone();
    if (cut.image.channels() == 1) cv::cvtColor(cut.image, cut.image, cv::COLOR_GRAY2BGR);
  }
  return cut;
}

Result<Dataset> ReadCutoutSource(const fs::path& path, formats::ReadOptions& read, Report& report) {
  if (!read.format) {
    GRASPKIT_TRY(read.format, formats::Detect(path));
  }
  return formats::Read(path, read, report);
}

Result<std::vector<Cutout>> LoadCutouts(const Dataset& dataset, const CutoutOptions& options, Report& report) {
  GRASPKIT_CHECK(options.margin_px >= 0 && options.margin_px <= 64, "margin_px must be within [0, 64]");
  std::vector<Result<std::vector<Cutout>>> per_sample(dataset.samples.size(), std::vector<Cutout>{});
  std::vector<Report> reports(dataset.samples.size());
  tbb::parallel_for(size_t{0}, dataset.samples.size(), [&](size_t i) {
    const Sample& sample = dataset.samples[i];
    if (sample.objects.empty()) return;
    Result<cv::Mat> photo = LoadPhoto(dataset, sample, options.pixels);
    if (!photo) {
      per_sample[i] = tl::unexpected(photo.error());
      return;
    }
    for (size_t k = 0; k < sample.objects.size(); ++k) {
      const Object& object = sample.objects[k];
      if (const Mask* mask = std::get_if<Mask>(&object.geometry); mask && !photo->empty() &&
                                                                  (mask->width != photo->cols || mask->height != photo->rows)) {
        per_sample[i] = Fail(fmt::format("object {} has a {}x{} mask on a {}x{} image", k, mask->width, mask->height,
                                         photo->cols, photo->rows),
                             dataset.root / sample.image_path);
        return;
      }
      const std::string key = sample.image_path + "#" + std::to_string(k);
      if (auto cut = MakeCutout(*photo, object, dataset.CategoryName(object.category_id), key, options, reports[i]))
        per_sample[i]->push_back(std::move(*cut));
    }
  });
  std::vector<Cutout> all;
  for (size_t i = 0; i < per_sample.size(); ++i) {
    if (!per_sample[i]) return tl::unexpected(per_sample[i].error());
    report.Merge(reports[i]);
    for (Cutout& cut : *per_sample[i]) all.push_back(std::move(cut));
  }
  if (all.empty()) {
    return Fail(fmt::format("no object with a polygon or mask to cut out ({} objects in {} images)", dataset.ObjectCount(),
                            dataset.samples.size()),
                dataset.root);
  }
  report.figures()["source_objects"] = all.size();
  return all;
}

}  // namespace graspkit::augment
