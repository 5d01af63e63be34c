// SPDX-License-Identifier: MIT
#include "formats/coco_layout.h"

#include <system_error>

namespace graspkit::formats {

CocoFileLayout CocoLayoutOf(const std::filesystem::path& json_file) {
  namespace fs = std::filesystem;
  CocoFileLayout layout;
  const std::string stem = json_file.stem().string();
  const std::string prefix = "instances_";
  if (stem.size() > prefix.size() && stem.compare(0, prefix.size(), prefix) == 0) layout.split = stem.substr(prefix.size());
  fs::path folder = json_file.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  auto is_dir = [&](const fs::path& p) { return fs::is_directory(p, ec); };
  if (folder.filename() == "annotations") {
    const fs::path top = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
    if (!layout.split.empty() && is_dir(top / layout.split)) layout.image_root = top / layout.split;
    else if (is_dir(top / "images")) layout.image_root = top / "images";
    else layout.image_root = top;
  } else {
    layout.image_root = is_dir(folder / "images") ? folder / "images" : folder;
  }
  return layout;
}

}  // namespace graspkit::formats
