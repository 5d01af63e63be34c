// SPDX-License-Identifier: MIT
// COCO's folder layouts and registry entry (formats/coco.h).
#include "formats/coco_layout.h"

#include <fstream>
#include <map>
#include <system_error>

#include "core/files.h"
#include "formats/coco.h"
#include "formats/io.h"
#include "formats/layout_support.h"
#include "formats/read_support.h"
#include "formats/write_support.h"

namespace graspkit::formats {

namespace {

// Whether the first bytes of a JSON file look like a COCO instances object.
bool LooksLikeCoco(const fs::path& file) {
  const std::string head = ReadHead(file, 64 * 1024);
  const size_t first = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first == std::string::npos || head[first] != '{') return false;
  if (head.find("\"shapes\"") != std::string::npos) return false;  // LabelMe
  return head.find("\"images\"") != std::string::npos || head.find("\"annotations\"") != std::string::npos ||
         head.find("\"categories\"") != std::string::npos;
}

// The instances files of a folder: annotations/*.json, else *.json directly in it when
// there are only a few (a folder of thousands of JSON files is a per-image format such as
// LabelMe, not worth sniffing file by file).
constexpr size_t kMaxLooseCocoFiles = 8;
std::vector<fs::path> InstanceFiles(const fs::path& folder) {
  for (const fs::path& dir : {folder / "annotations", folder}) {
    if (!IsDir(dir)) continue;
    if (dir == folder && SomeFiles(dir, ".json", kMaxLooseCocoFiles + 1).size() > kMaxLooseCocoFiles) return {};
    auto files = ListFiles(dir, {".json"});
    if (!files) continue;
    std::vector<fs::path> coco;
    for (const fs::path& f : *files)
      if (!IsConfigPath(f) && LooksLikeCoco(f)) coco.push_back(f);  // a config has an "images" key
    if (!coco.empty()) return coco;
  }
  return {};
}

// A file_name that can sit below an images folder as it is.
bool IsPlainRelative(const std::string& name) {
  if (name.empty()) return false;
  const fs::path p(name);
  if (p.is_absolute() || name.find('\\') != std::string::npos) return false;
  for (const fs::path& part : p)
    if (part == ".." || part == ".") return false;
  return true;
}

// Strips a leading "<split>/" or "images/<split>/" (what reading several split files
// under one root puts in front of file_name).
std::string FileNameInSplit(const std::string& image_path, const std::string& split) {
  for (const std::string& prefix : {split + "/", "images/" + split + "/"})
    if (!split.empty() && image_path.compare(0, prefix.size(), prefix) == 0) return image_path.substr(prefix.size());
  return image_path;
}

}  // namespace

CocoFileLayout CocoLayoutOf(const fs::path& json_file) {
  CocoFileLayout layout;
  const std::string stem = json_file.stem().string();
  const std::string prefix = "instances_";
  if (stem.size() > prefix.size() && stem.compare(0, prefix.size(), prefix) == 0) layout.split = stem.substr(prefix.size());
  fs::path folder = json_file.parent_path();
  if (folder.empty()) folder = ".";
  if (folder.filename() == "annotations") {
    const fs::path top = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
    layout.image_root = top;
    for (const fs::path& candidate : {top / "images" / layout.split, top / layout.split, top / "images"}) {
      if ((layout.split.empty() && candidate != top / "images") || !IsDir(candidate)) continue;
      layout.image_root = candidate;
      break;
    }
  } else {
    layout.image_root = IsDir(folder / "images") ? folder / "images" : folder;
  }
  if (layout.split == kCocoDefaultSplit) layout.split.clear();
  return layout;
}

int DetectCoco(const fs::path& path) {
  if (!IsDir(path)) return LowerExtension(path) == ".json" && LooksLikeCoco(path) ? 50 : 0;
  return InstanceFiles(path).empty() ? 0 : 90;
}

Result<Dataset> ReadCocoLayout(const fs::path& path, const ReadOptions& options, Report& report) {
  if (!IsDir(path)) return ReadCoco(path, options, report);
  const std::vector<fs::path> files = InstanceFiles(path);
  if (files.empty()) return Fail("no COCO instances JSON (annotations/*.json)", path);
  if (files.size() == 1) return ReadCoco(files.front(), options, report);
  // Several split files: one dataset under `path`, image paths relative to it.
  Dataset merged;
  merged.root = path;
  std::map<int, std::string> category_names;
  for (const fs::path& file : files) {
    GRASPKIT_TRY(Dataset part, ReadCoco(file, options, report));
    for (const Category& c : part.categories) {
      auto [it, fresh] = category_names.emplace(c.id, c.name);
      if (fresh) merged.categories.push_back(c);
      else if (it->second != c.name)
        return Fail("category id " + std::to_string(c.id) + " is '" + c.name + "' here but '" + it->second +
                        "' in another split file",
                    file);
    }
    const fs::path prefix = part.root.lexically_relative(path);
    for (Sample& sample : part.samples) {
      if (!prefix.empty() && prefix != ".") sample.image_path = (prefix / sample.image_path).generic_string();
      merged.samples.push_back(std::move(sample));
    }
    for (auto& [key, value] : part.attributes) merged.attributes.emplace(key, std::move(value));
  }
  return merged;
}

Result<std::vector<ImagePlacement>> WriteCocoLayout(const Dataset& dataset, const WriteTarget& target,
                                                    const WriteOptions& options, Report& report) {
  CocoWriteOptions coco_options;
  coco_options.recompute_area = options.recompute_area;
  coco_options.rle = options.coco_rle;
  if (LowerExtension(target.target) == ".json") {
    GRASPKIT_RETURN_IF_ERROR(WriteFileParts(target.staging, FormatPreparedCocoBlocks(dataset, coco_options, report)));
    if (options.images != ImageMode::kNone)
      report.Count("images not placed (a single COCO file has no image folder: write to a folder for that)",
                   static_cast<int64_t>(dataset.samples.size()));
    return std::vector<ImagePlacement>{};
  }
  Result<std::vector<std::string>> names = OutputNames(dataset, /*six_digit=*/options.six_digit_names, target);
  if (!names) return Fail(names.error());
  struct Part {
    std::vector<const Sample*> samples;
    std::vector<std::string> file_names;
  };
  std::map<std::string, Part> splits;
  std::vector<ImagePlacement> placements;
  int64_t renamed = 0;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& sample = dataset.samples[i];
    const std::string split = sample.split.empty() ? kCocoDefaultSplit : sample.split;
    std::string file_name = FileNameInSplit(sample.image_path, sample.split);
    if (options.six_digit_names || !IsPlainRelative(file_name)) {
      file_name = (*names)[i] + ImageExtension(sample);
      renamed += !options.six_digit_names;
    }
    if (HasImage(sample)) placements.push_back({i, fs::path("images") / split / file_name});
    Part& part = splits[split];
    part.samples.push_back(&sample);
    part.file_names.push_back(std::move(file_name));
  }
  report.Count("image file names that were not plain relative paths replaced by the image's name", renamed);
  if (splits.empty()) splits[kCocoDefaultSplit];
  for (auto& [split, part] : splits)
    GRASPKIT_RETURN_IF_ERROR(WriteFileParts(target.staging / "annotations" / ("instances_" + split + ".json"),
                                            FormatPreparedCocoPart(dataset, std::move(part.samples),
                                                                   std::move(part.file_names), coco_options, report)));
  return placements;
}

Capabilities CocoCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kBox, GeometryKind::kPolygon, GeometryKind::kMask};
  caps.difficult = caps.truncated = caps.occluded = caps.iscrowd = true;
  caps.group_id = caps.track_id = caps.score = caps.keypoints = true;
  caps.object_attributes = caps.sample_attributes = caps.dataset_attributes = caps.category_attributes = true;
  caps.unused_categories = true;
  caps.bbox = true;
  caps.splits = true;
  return caps;
}

}  // namespace graspkit::formats
