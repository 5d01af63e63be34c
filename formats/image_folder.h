// SPDX-License-Identifier: MIT
// Finding the image of a label file by its stem, and the size of a sample's image, for the
// label formats that do not store it (DOTA, YOLO, grasp lists). Private to formats/.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::formats {

// The image files of one folder (not below it), listed once.
class ImageFolder {
 public:
  ImageFolder() = default;
  explicit ImageFolder(const std::filesystem::path& dir);
  // The file name of the image whose stem is `stem` (the first in name order when several
  // extensions exist), or nullopt.
  std::optional<std::string> Find(const std::string& stem) const;
  bool empty() const { return by_stem_.empty(); }

 private:
  std::map<std::string, std::string> by_stem_;
};

// Sets the sample's width, height and channels from the image file `image`; when it is
// absent, leaves them 0 and counts "image sizes unknown (no image file)". Fails on a file
// that is not a readable image.
Status FillImageSize(Sample& sample, const std::filesystem::path& image, Report& report);

}  // namespace graspkit::formats
