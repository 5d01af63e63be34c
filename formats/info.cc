// SPDX-License-Identifier: MIT
// `graspkit info`: what a user checks before training (formats/convert.h).
#include <map>

#include <fmt/format.h>

#include "formats/convert.h"

namespace graspkit::formats {
namespace {

using nlohmann::ordered_json;

struct ClassCounts {
  int64_t objects = 0;
  int64_t images = 0;
};

// "a 3, b 1" from ordered figures.
std::string Inline(const ordered_json& counts) {
  std::string out;
  for (const auto& [key, value] : counts.items()) out += (out.empty() ? "" : ", ") + key + " " + value.dump();
  return out.empty() ? "none" : out;
}

}  // namespace

void Describe(const Dataset& dataset, Report& report) {
  std::map<int, ClassCounts> per_class;
  std::map<size_t, int64_t> histogram;
  std::map<std::string, int64_t> sizes, splits, attributes;
  int64_t kinds[8] = {};
  ordered_json flags = {{"difficult", 0}, {"truncated", 0}, {"occluded", 0}, {"iscrowd", 0},
                        {"group_id", 0},  {"track_id", 0},  {"score", 0},    {"grasps", 0}};
  for (const Sample& s : dataset.samples) {
    histogram[s.objects.size()]++;
    sizes[s.width > 0 && s.height > 0 ? fmt::format("{}x{}", s.width, s.height) : "unknown"]++;
    splits[s.split.empty() ? "(none)" : s.split]++;
    std::map<int, bool> seen;
    for (const Object& o : s.objects) {
      per_class[o.category_id].objects++;
      if (!seen[o.category_id]) per_class[o.category_id].images++, seen[o.category_id] = true;
      kinds[static_cast<int>(KindOf(o.geometry))]++;
      flags["difficult"] = flags["difficult"].get<int64_t>() + o.difficult;
      flags["truncated"] = flags["truncated"].get<int64_t>() + o.truncated;
      flags["occluded"] = flags["occluded"].get<int64_t>() + o.occluded;
      flags["iscrowd"] = flags["iscrowd"].get<int64_t>() + o.iscrowd;
      flags["group_id"] = flags["group_id"].get<int64_t>() + o.group_id.has_value();
      flags["track_id"] = flags["track_id"].get<int64_t>() + o.track_id.has_value();
      flags["score"] = flags["score"].get<int64_t>() + o.score.has_value();
      flags["grasps"] = flags["grasps"].get<int64_t>() + static_cast<int64_t>(o.grasps.size());
      for (const auto& [key, value] : o.attributes)
        if (key.find(':') == std::string::npos) attributes[key]++;
    }
  }

  ordered_json& f = report.figures();
  f["samples"] = dataset.samples.size();
  f["objects"] = dataset.ObjectCount();
  ordered_json classes = ordered_json::array();
  for (const Category& c : dataset.categories)
    classes.push_back({{"id", c.id}, {"name", c.name}, {"objects", per_class[c.id].objects},
                       {"images", per_class[c.id].images}});
  for (const auto& [id, counts] : per_class)
    if (!dataset.FindCategory(id))
      classes.push_back({{"id", id}, {"name", dataset.CategoryName(id)}, {"objects", counts.objects},
                         {"images", counts.images}});
  f["classes"] = classes;
  ordered_json per_image = ordered_json::object();
  for (const auto& [n, images] : histogram) per_image[std::to_string(n)] = images;
  f["objects_per_image"] = per_image;
  ordered_json geometry = ordered_json::object();
  for (int k = 0; k < 8; ++k)
    if (kinds[k]) geometry[KindName(static_cast<GeometryKind>(k))] = kinds[k];
  f["geometry"] = geometry;
  auto to_json = [](const std::map<std::string, int64_t>& m) {
    ordered_json out = ordered_json::object();
    for (const auto& [k, v] : m) out[k] = v;
    return out;
  };
  f["image_sizes"] = to_json(sizes);
  f["splits"] = to_json(splits);
  f["flags"] = flags;
  f["attributes"] = to_json(attributes);

  std::string& t = report.text();
  t += fmt::format("samples: {}  objects: {}  classes: {}\n", dataset.samples.size(), dataset.ObjectCount(),
                   classes.size());
  t += fmt::format("  {:>4}  {:<24} {:>8} {:>8}\n", "id", "class", "objects", "images");
  for (const ordered_json& c : classes)
    t += fmt::format("  {:>4}  {:<24} {:>8} {:>8}\n", c["id"].get<int>(), c["name"].get<std::string>(),
                     c["objects"].get<int64_t>(), c["images"].get<int64_t>());
  t += "objects per image:\n";
  for (const auto& [n, images] : histogram) t += fmt::format("  {:>4}: {} image{}\n", n, images, images == 1 ? "" : "s");
  t += "geometry: " + Inline(geometry) + "\n";
  t += "image sizes: " + Inline(f["image_sizes"]) + "\n";
  t += "splits: " + Inline(f["splits"]) + "\n";
  t += "flags: " + Inline(flags) + "\n";
  t += "object attributes: " + Inline(f["attributes"]) + "\n";
}

Status Info(const std::filesystem::path& path, const ReadOptions& options, Report& report) {
  ReadOptions read = options;
  if (!read.format) {
    GRASPKIT_TRY(read.format, Detect(path));
  }
  GRASPKIT_TRY(const Dataset dataset, Read(path, read, report));
  report.figures()["path"] = path.string();
  report.figures()["format"] = FormatName(*read.format);
  report.text() += fmt::format("{} ({})\n", path.string(), FormatName(*read.format));
  Describe(dataset, report);
  return {};
}

}  // namespace graspkit::formats
