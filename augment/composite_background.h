// SPDX-License-Identifier: MIT
// The photos composite scenes are pasted onto (a platform, a table), each with the
// regions where objects may land.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "augment/composite_config.h"
#include "core/error.h"
#include "core/geometry.h"

namespace graspkit::augment {

struct Background {
  std::string name;  // file name, as the regions map names it
  cv::Mat image;     // BGR 8-bit at the output size
  std::vector<std::vector<Point>> regions;  // output frame; the whole image when none were given
  Mask region_mask;  // the regions' pixels (pycocotools raster), output frame
  Box region_box;    // extent of the regions
};

class BackgroundSet {
 public:
  // The images in `dir` (.jpg, .jpeg, .png, .bmp, .tif, .tiff), sorted by name. Each is
  // decoded once to learn its size; they stay in memory while they fit in `cache_bytes`,
  // else are decoded again when used. Fails on an empty folder, an unreadable image, or
  // a regions entry naming no image in the folder.
  static Result<BackgroundSet> Open(const std::filesystem::path& dir, const CompositeConfig& config, size_t cache_bytes);
  // Backgrounds already in memory (name, BGR image).
  static Result<BackgroundSet> FromImages(std::vector<std::pair<std::string, cv::Mat>> images, const CompositeConfig& config);

  size_t size() const { return names_.size(); }
  const std::string& name(size_t i) const { return names_[i]; }
  // Output size of background i.
  cv::Size OutputSize(size_t i) const { return output_sizes_[i]; }
  // Background i, resized and with its regions; safe to call from several threads.
  Result<Background> Get(size_t i) const;

 private:
  Status Add(const std::string& name, const std::filesystem::path& path, cv::Mat image, const CompositeConfig& config,
             bool keep);
  Result<cv::Mat> Load(size_t i) const;

  std::vector<std::string> names_;
  std::vector<std::filesystem::path> paths_;  // empty for in-memory backgrounds
  std::vector<cv::Size> output_sizes_;
  std::vector<cv::Mat> cached_;               // resized images; empty when not kept
  std::vector<std::vector<std::vector<Point>>> regions_;
  std::vector<Mask> region_masks_;
};

}  // namespace graspkit::augment
