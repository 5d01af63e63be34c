// SPDX-License-Identifier: MIT
#include "augment/composite_background.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "core/files.h"
#include "core/geometry_ops.h"
#include "core/image_codecs.h"
#include "core/rle.h"

namespace graspkit::augment {

namespace {

cv::Mat ToOutputSize(cv::Mat image, cv::Size output) {
  if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  if (image.size() != output) cv::resize(image, image, output, 0, 0, cv::INTER_AREA);
  return image;
}

Status CheckRegionNames(const CompositeConfig& config, const std::vector<std::string>& names, const std::string& where) {
  for (const auto& [name, polygons] : config.regions) {
    if (std::find(names.begin(), names.end(), name) == names.end())
      return Fail(fmt::format("regions names '{}', which is not a background here", name), where);
  }
  return {};
}

}  // namespace

Status BackgroundSet::Add(const std::string& name, const std::filesystem::path& path, cv::Mat image,
                          const CompositeConfig& config, bool keep) {
  if (image.empty()) return Fail("cannot decode background image", path.empty() ? name : path.string());
  const cv::Size source = image.size();
  const cv::Size output = config.size.area() > 0 ? config.size : source;
  const double sx = static_cast<double>(output.width) / source.width, sy = static_cast<double>(output.height) / source.height;
  std::vector<std::vector<Point>> regions;
  if (auto it = config.regions.find(name); it != config.regions.end()) {
    for (const auto& ring : it->second) {
      std::vector<Point> scaled;
      for (const Point& p : ring) scaled.push_back({p.x * sx, p.y * sy});
      regions.push_back(std::move(scaled));
    }
  } else {
    regions.push_back({{0, 0}, {1.0 * output.width, 0}, {1.0 * output.width, 1.0 * output.height}, {0, 1.0 * output.height}});
  }
  Mask mask = rle::FromPolygon(Polygon{regions}, output.height, output.width);
  if (rle::Area(mask) <= 0)
    return Fail(fmt::format("the regions of background '{}' cover no pixel of it", name), path.empty() ? name : path.string());
  names_.push_back(name);
  paths_.push_back(path);
  output_sizes_.push_back(output);
  cached_.push_back(keep ? ToOutputSize(image, output) : cv::Mat());
  regions_.push_back(std::move(regions));
  region_masks_.push_back(std::move(mask));
  return {};
}

Result<BackgroundSet> BackgroundSet::Open(const std::filesystem::path& dir, const CompositeConfig& config, size_t cache_bytes) {
  GRASPKIT_TRY(const auto files, ListFiles(dir, {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff"}));
  if (files.empty()) return Fail("no background images (.jpg, .jpeg, .png, .bmp, .tif, .tiff) in this folder", dir);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.filename().string());
  GRASPKIT_RETURN_IF_ERROR(CheckRegionNames(config, names, dir.string()));
  BackgroundSet set;
  size_t used = 0;
  for (const auto& file : files) {
    cv::Mat image = ReadImage(file.string(), cv::IMREAD_COLOR);
    const cv::Size output = config.size.area() > 0 ? config.size : image.size();
    const size_t bytes = static_cast<size_t>(output.area()) * 3;
    const bool keep = used + bytes <= cache_bytes;
    if (keep) used += bytes;
    GRASPKIT_RETURN_IF_ERROR(set.Add(file.filename().string(), file, std::move(image), config, keep));
  }
  return set;
}

Result<BackgroundSet> BackgroundSet::FromImages(std::vector<std::pair<std::string, cv::Mat>> images,
                                                const CompositeConfig& config) {
  if (images.empty()) return Fail("no background images");
  std::vector<std::string> names;
  for (const auto& [name, image] : images) names.push_back(name);
  GRASPKIT_RETURN_IF_ERROR(CheckRegionNames(config, names, "backgrounds"));
  BackgroundSet set;
  for (auto& [name, image] : images) GRASPKIT_RETURN_IF_ERROR(set.Add(name, {}, image, config, /*keep=*/true));
  return set;
}

Result<cv::Mat> BackgroundSet::Load(size_t i) const {
  if (!cached_[i].empty()) return cached_[i];
  cv::Mat image = ReadImage(paths_[i].string(), cv::IMREAD_COLOR);
  if (image.empty()) return Fail("cannot decode background image", paths_[i]);
  return ToOutputSize(image, output_sizes_[i]);
}

Result<Background> BackgroundSet::Get(size_t i) const {
  GRASPKIT_TRY(cv::Mat image, Load(i));
  Background b;
  b.name = names_[i];
  b.image = std::move(image);
  b.regions = regions_[i];
  b.region_mask = region_masks_[i];
  std::vector<Point> all;
  for (const auto& ring : b.regions) all.insert(all.end(), ring.begin(), ring.end());
  b.region_box = BoundingBox(all);
  return b;
}

}  // namespace graspkit::augment
