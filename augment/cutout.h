// SPDX-License-Identifier: MIT
// Labelled objects cut out of their photos, ready to be pasted (composite scenes) or set
// moving (mask sequences): a crop of the photo, the object's pixels over the crop, and
// the object's labels moved into the crop's pixel frame (core/geometry.h frame, origin
// at the crop's top-left corner).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::augment {

struct Cutout {
  std::string key;  // "<image path>#<object index>", names the source in reports and graphs
  int category_id = 0;
  std::string class_name;
  Object object;     // polygon or mask geometry, grasps, keypoints; crop frame
  cv::Mat image;     // the crop of the photo, BGR 8-bit; empty when only masks were loaded
  cv::Mat mask;      // CV_8U, 1 on the object's pixels, crop size
  cv::Point origin;  // the crop's top-left pixel in the photo
  Point centroid;    // mean of the object's pixel centres, crop frame
  double area_px = 0;
};

enum class CutoutPixels { kLoad, kMaskOnly };

struct CutoutOptions {
  int margin_px = 4;          // photo pixels kept around the object (edge blending samples them), 0..64
  CutoutPixels pixels = CutoutPixels::kLoad;
  double min_area_px = 16;    // objects with fewer pixels are skipped (counted), >= 0
};

// Every object of `dataset` labelled with a polygon or a mask, in dataset order. Objects
// of other kinds, crowd regions and tiny ones are skipped and counted in `report`.
// Photos are read from dataset.root / image_path, or decoded from the label's embedded
// image. Fails on an unreadable photo, a mask whose size differs from its photo, or a
// dataset with no usable object ("no object with a polygon or mask ...").
Result<std::vector<Cutout>> LoadCutouts(const Dataset& dataset, const CutoutOptions& options, Report& report);

// Reads the dataset objects are cut from (formats::Read), detecting its format when
// read.format is empty and recording it there.
Result<Dataset> ReadCutoutSource(const std::filesystem::path& path, formats::ReadOptions& read, Report& report);

// A cutout from an object already in memory (tests, callers with their own photos): the
// photo may be empty for mask-only use. Returns nothing for an unusable object.
std::optional<Cutout> MakeCutout(const cv::Mat& photo, const Object& object, const std::string& class_name,
                                 const std::string& key, const CutoutOptions& options, Report& report);

}  // namespace graspkit::augment
