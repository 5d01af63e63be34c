// SPDX-License-Identifier: MIT
// Ultralytics' data.yaml: the dataset root, the image sources of each split and the class
// names (formats/yolo.h). Private to formats/.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::formats {

struct YoloDataYaml {
  std::filesystem::path root;  // `path`, resolved against data.yaml's folder
  // Split name -> its image sources (folders, or .txt files listing image paths).
  std::vector<std::pair<std::string, std::vector<std::filesystem::path>>> splits;
  std::vector<std::string> names;  // by class index; "k" for an index a map leaves out
  bool has_names = false;
  Attributes extras;  // every other key, as JSON
};

// Reads `file`. train/val/test, and any other key whose value names existing image
// folders or list files, are splits. A relative `path` that does not exist beside
// data.yaml (Ultralytics resolves it against its own datasets folder) falls back to
// data.yaml's folder, with a warning.
Result<YoloDataYaml> ReadDataYaml(const std::filesystem::path& file, Report& report);

// data.yaml text: each (split, image folder relative to data.yaml), nc, names as a map,
// then `extras`. No `path` key, so that Ultralytics uses data.yaml's folder.
std::string FormatDataYaml(const std::vector<std::pair<std::string, std::string>>& splits,
                           const std::vector<std::string>& names, const Attributes& extras);

}  // namespace graspkit::formats
