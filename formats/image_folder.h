// SPDX-License-Identifier: MIT
// Finding the image of a label file by its stem or by the name it gives, and the size of a
// sample's image, for the label formats that do not store it (DOTA, YOLO, grasp lists).
// Private to formats/, but for ImageNames, which annotate's lint resolves images with as
// the VOC reader does.
#pragma once

#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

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

// The image files of one folder, listed once, for label files that name their image (VOC,
// roLabelImg): by that name, else by its stem (roLabelImg writes names without
// extension), else the image named like the label file. The stems are indexed on the
// first name not found (most datasets never need them); Resolve may be called from many
// threads at once.
class ImageNames {
 public:
  explicit ImageNames(const std::filesystem::path& dir);
  ImageNames(const ImageNames&) = delete;
  ImageNames& operator=(const ImageNames&) = delete;

  struct Found {
    std::string name;  // as named (or the label file's stem) when not found
    bool exists = false;
  };
  Found Resolve(const std::string& filename, const std::string& label_stem) const;

 private:
  std::unordered_set<std::string> names_;
  mutable std::once_flag stems_indexed_;
  mutable std::unordered_map<std::string, std::set<std::string>> by_stem_;  // name order
};

// Sets the sample's width, height and channels from the image file `image`; when it is
// absent, leaves them 0 and counts "image sizes unknown (no image file)". Fails on a file
// that is not a readable image.
Status FillImageSize(Sample& sample, const std::filesystem::path& image, Report& report);

}  // namespace graspkit::formats
