// SPDX-License-Identifier: MIT
#include "formats/format.h"

#include "formats/derive.h"

#include <array>

namespace graspkit::formats {
namespace {

struct Names {
  Format format;
  const char* name;     // command line
  const char* display;  // reports
};

constexpr std::array<Names, 12> kNames = {{
    {Format::kVoc, "voc", "VOC"},
    {Format::kRoLabelImg, "rolabelimg", "roLabelImg"},
    {Format::kLabelMe, "labelme", "LabelMe"},
    {Format::kDota, "dota", "DOTA"},
    {Format::kCoco, "coco", "COCO"},
    {Format::kYolo, "yolo", "YOLO"},
    {Format::kYoloSeg, "yolo-seg", "YOLO-seg"},
    {Format::kYoloObb, "yolo-obb", "YOLO-OBB"},
    {Format::kCornell, "cornell", "Cornell"},
    {Format::kJacquard, "jacquard", "Jacquard"},
    {Format::kBoxList, "boxlist", "box list"},
    {Format::kWebDataset, "webdataset", "webdataset"},
}};

}  // namespace

const char* FormatName(Format format) {
  for (const Names& n : kNames)
    if (n.format == format) return n.name;
  return "unknown";
}

const char* DisplayName(Format format) {
  for (const Names& n : kNames)
    if (n.format == format) return n.display;
  return "unknown";
}

std::vector<Format> AllFormats() {
  std::vector<Format> all;
  for (const Names& n : kNames) all.push_back(n.format);
  return all;
}

Result<Format> ParseFormat(const std::string& name) {
  for (const Names& n : kNames)
    if (name == n.name) return n.format;
  std::string list;
  for (const Names& n : kNames) list += std::string(list.empty() ? "" : ", ") + n.name;
  return Fail("unknown format '" + name + "' (known: " + list + ")");
}

}  // namespace graspkit::formats
