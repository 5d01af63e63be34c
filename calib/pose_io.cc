// SPDX-License-Identifier: MIT
#include "calib/pose_io.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "calib/json_parse.h"
#include "calib/views.h"
#include "core/files.h"
#include "core/json_text.h"

namespace graspkit::calib {
namespace {

namespace fs = std::filesystem;

// Seven numbers in file order: x y z and q1..q4 in `order`.
struct RawPose {
  std::array<double, 7> v{};
  QuaternionOrder order = QuaternionOrder::kXyzw;
};

Result<NamedPose> Finish(const RawPose& raw, std::string name, const std::string& path, const std::string& where,
                         const PoseFormat& format) {
  static const char* kNames[7] = {"x", "y", "z", "q1", "q2", "q3", "q4"};
  for (int k = 0; k < 7; ++k)
    if (!std::isfinite(raw.v[k]))
      return Fail(fmt::format("{} is {} (not a finite number)", k < 3 ? kNames[k] : "a quaternion component", raw.v[k]),
                  path, where);
  const double* q = raw.v.data() + 3;
  Eigen::Quaterniond quaternion = raw.order == QuaternionOrder::kXyzw ? Eigen::Quaterniond(q[3], q[0], q[1], q[2])
                                                                      : Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  const double norm = quaternion.norm();
  if (std::abs(norm - 1.0) > 1e-3)
    return Fail(fmt::format("quaternion (qx {}, qy {}, qz {}, qw {}) has norm {:.6g}, not 1 (check the quaternion "
                            "order and the values)",
                            quaternion.x(), quaternion.y(), quaternion.z(), quaternion.w(), norm),
                path, where);
  const double scale = format.unit == LengthUnit::kMillimetre ? 1e-3 : 1.0;
  Rigid pose = MakeRigid(quaternion.normalized(), Eigen::Vector3d(raw.v[0], raw.v[1], raw.v[2]) * scale);
  if (format.direction == PoseDirection::kChildFromParent) pose = pose.inverse();
  return NamedPose{std::move(name), pose, where.empty() ? path : path + ":" + where};
}

std::string StemOf(const std::string& name) { return fs::path(name).stem().string(); }

// ---- YAML ----

Result<double> YamlNumber(const YAML::Node& map, const std::string& key, const std::string& path,
                          const std::string& where) {
  const YAML::Node node = map[key];
  if (!node) return Fail(fmt::format("missing key '{}'", key), path, where);
  const std::string& s = node.Scalar();
  if (s == ".nan" || s == ".NaN" || s == "nan" || s == "NaN") return std::nan("");
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return Fail(fmt::format("'{}' is not a number", s), path, where.empty() ? key : where + "." + key);
  }
}

Result<NamedPose> YamlPose(const YAML::Node& map, std::string name, const std::string& path, const std::string& where,
                           const PoseFormat& format) {
  if (!map.IsMap()) return Fail("expected a map with x, y, z, qx, qy, qz, qw", path, where);
  RawPose raw;
  const char* keys[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  for (int k = 0; k < 7; ++k) {
    GRASPKIT_TRY(raw.v[k], YamlNumber(map, keys[k], path, where));
  }
  for (const char* key : {"name", "image"}) {
    if (!map[key]) continue;
    if (!map[key].IsScalar()) return Fail(fmt::format("'{}' must be text", key), path, where);
    name = key == std::string("image") ? StemOf(map[key].Scalar()) : map[key].Scalar();
  }
  return Finish(raw, std::move(name), path, where, format);
}

Result<YAML::Node> LoadYaml(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Fail(e.msg, path, fmt::format("line {}", e.mark.line + 1));
  }
}

Result<PoseSet> ReadYamlFolder(const fs::path& dir, const PoseFormat& format) {
  GRASPKIT_TRY(std::vector<fs::path> files, ListFiles(dir, {".yaml", ".yml"}));
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return NaturalLess(a.filename().string(), b.filename().string()); });
  if (files.empty()) return Fail("no pose files (.yaml, .yml) in the folder", dir);
  PoseSet set;
  set.named = true;
  for (const fs::path& file : files) {
    GRASPKIT_TRY(const std::string text, ReadFile(file));
    GRASPKIT_TRY(const YAML::Node root, LoadYaml(text, file.string()));
    GRASPKIT_TRY(NamedPose pose, YamlPose(root, file.stem().string(), file.string(), "", format));
    set.poses.push_back(std::move(pose));
  }
  return set;
}

Result<PoseSet> ReadYamlList(const std::string& text, const fs::path& path, const PoseFormat& format) {
  GRASPKIT_TRY(YAML::Node root, LoadYaml(text, path.string()));
  std::string prefix;
  if (root.IsMap() && root["poses"]) {
    root = root["poses"];
    prefix = "poses";
  } else if (root.IsMap() && root["x"]) {
    GRASPKIT_TRY(NamedPose pose, YamlPose(root, path.stem().string(), path.string(), "", format));
    return PoseSet{{std::move(pose)}, {}, true};
  }
  if (!root.IsSequence()) return Fail("expected a list of poses (or poses: [...])", path);
  PoseSet set;
  set.named = true;
  for (size_t k = 0; k < root.size(); ++k) {
    GRASPKIT_TRY(NamedPose pose, YamlPose(root[k], "", path.string(), fmt::format("{}[{}]", prefix, k), format));
    set.named = set.named && !pose.name.empty();
    set.poses.push_back(std::move(pose));
  }
  return set;
}

// ---- CSV ----

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::stringstream ss(line);
  while (std::getline(ss, field, ',')) {
    const size_t a = field.find_first_not_of(" \t\r\"");
    const size_t b = field.find_last_not_of(" \t\r\"");
    out.push_back(a == std::string::npos ? "" : field.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool ParseDouble(const std::string& s, double& out) {
  if (s == "nan" || s == "NaN" || s == "NAN") {
    out = std::nan("");
    return true;
  }
  return ParseWholeNumber(s, out);
}

Result<PoseSet> ReadCsv(const std::string& text, const fs::path& path, const PoseFormat& format) {
  std::stringstream ss(text);
  std::string line;
  int line_number = 0;
  std::vector<int> columns;  // file column of x y z q1 q2 q3 q4
  int name_column = -1;
  QuaternionOrder order = format.order;
  PoseSet set;
  set.named = true;
  bool header_seen = false;
  while (std::getline(ss, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::vector<std::string> fields = SplitCsv(line);
    const std::string where = fmt::format("line {}", line_number);
    const bool header = std::find(fields.begin(), fields.end(), "x") != fields.end() ||
                        std::find(fields.begin(), fields.end(), "qw") != fields.end();
    if (!header_seen && columns.empty() && header) {
      // A header: named columns decide the quaternion order.
      const char* keys[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
      columns.assign(7, -1);
      for (size_t c = 0; c < fields.size(); ++c) {
        for (int k = 0; k < 7; ++k)
          if (fields[c] == keys[k]) columns[k] = static_cast<int>(c);
        if (fields[c] == "name" || fields[c] == "image") name_column = static_cast<int>(c);
      }
      for (int k = 0; k < 7; ++k)
        if (columns[k] < 0) return Fail(fmt::format("header has no column '{}'", keys[k]), path, where);
      order = QuaternionOrder::kXyzw;
      header_seen = true;
      continue;
    }
    if (columns.empty()) {
      if (fields.size() != 7 && fields.size() != 8)
        return Fail(fmt::format("{} fields; expected [name,] x, y, z and 4 quaternion values", fields.size()), path,
                    where);
      const int first = fields.size() == 8 ? 1 : 0;
      name_column = first == 1 ? 0 : -1;
      for (int k = 0; k < 7; ++k) columns.push_back(first + k);
    }
    RawPose raw;
    raw.order = order;
    for (int k = 0; k < 7; ++k) {
      if (columns[k] >= static_cast<int>(fields.size()))
        return Fail(fmt::format("{} fields; the header names {} columns", fields.size(),
                                *std::max_element(columns.begin(), columns.end()) + 1),
                    path, where);
      if (!ParseDouble(fields[columns[k]], raw.v[k]))
        return Fail(fmt::format("'{}' is not a number", fields[columns[k]]), path,
                    fmt::format("line {}, column {}", line_number, columns[k] + 1));
    }
    std::string name = name_column >= 0 && name_column < static_cast<int>(fields.size()) ? StemOf(fields[name_column]) : "";
    set.named = set.named && !name.empty();
    GRASPKIT_TRY(NamedPose pose, Finish(raw, std::move(name), path.string(), where, format));
    set.poses.push_back(std::move(pose));
  }
  if (set.poses.empty()) return Fail("no poses in the file", path);
  return set;
}

// ---- JSON ----

Result<double> JsonNumber(const nlohmann::json& value, const std::string& path, const std::string& where) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    double out = 0;
    if (ParseDouble(value.get<std::string>(), out) && std::isnan(out)) return out;
  }
  if (value.is_null()) return std::nan("");  // nlohmann writes NaN as null
  return Fail(fmt::format("{} is not a number", JsonText(value)), path, where);
}

Result<NamedPose> JsonPose(const nlohmann::json& item, const std::string& path, const std::string& where,
                           const PoseFormat& format) {
  if (!item.is_object()) return Fail("expected an object with x, y, z, qx, qy, qz, qw", path, where);
  RawPose raw;
  if (item.contains("position") || item.contains("quaternion")) {
    if (!item.contains("position") || !item["position"].is_array() || item["position"].size() != 3)
      return Fail("\"position\" must be [x, y, z]", path, where);
    if (!item.contains("quaternion") || !item["quaternion"].is_array() || item["quaternion"].size() != 4)
      return Fail(fmt::format("\"quaternion\" must be 4 numbers ({})", format.order == QuaternionOrder::kXyzw ? "x, y, z, w" : "w, x, y, z"),
                  path, where);
    for (int k = 0; k < 3; ++k) {
      GRASPKIT_TRY(raw.v[k], JsonNumber(item["position"][k], path, fmt::format("{}.position[{}]", where, k)));
    }
    for (int k = 0; k < 4; ++k) {
      GRASPKIT_TRY(raw.v[3 + k], JsonNumber(item["quaternion"][k], path, fmt::format("{}.quaternion[{}]", where, k)));
    }
    raw.order = format.order;
  } else {
    const char* keys[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    for (int k = 0; k < 7; ++k) {
      if (!item.contains(keys[k])) return Fail(fmt::format("missing key '{}'", keys[k]), path, where);
      GRASPKIT_TRY(raw.v[k], JsonNumber(item[keys[k]], path, fmt::format("{}.{}", where, keys[k])));
    }
  }
  std::string name;
  if (item.contains("name") && item["name"].is_string()) name = item["name"].get<std::string>();
  if (item.contains("image") && item["image"].is_string()) name = StemOf(item["image"].get<std::string>());
  return Finish(raw, std::move(name), path, where, format);
}

Result<PoseSet> ReadJson(const std::string& text, const fs::path& path, const PoseFormat& format) {
  GRASPKIT_TRY(nlohmann::json root, ParseJsonText(text, path));
  std::string prefix = "$";
  if (root.is_object() && root.contains("poses")) {
    root = root["poses"];
    prefix = "$.poses";
  }
  if (!root.is_array()) return Fail("expected a list of poses (or {\"poses\": [...]})", path, "$");
  PoseSet set;
  set.named = true;
  for (size_t k = 0; k < root.size(); ++k) {
    GRASPKIT_TRY(NamedPose pose, JsonPose(root[k], path.string(), fmt::format("{}[{}]", prefix, k), format));
    set.named = set.named && !pose.name.empty();
    set.poses.push_back(std::move(pose));
  }
  if (set.poses.empty()) return Fail("no poses in the file", path, "$");
  return set;
}

void CheckUnits(const PoseFormat& format, const std::filesystem::path& path, PoseSet& set) {
  double largest = 0;
  for (const NamedPose& p : set.poses) largest = std::max(largest, p.parent_from_child.translation().norm());
  if (format.unit == LengthUnit::kMetre && largest > 20.0)
    set.warnings.push_back(fmt::format("{}: a translation is {:.1f} m long; if the file is in millimetres, say so "
                                       "(pose units mm)",
                                       path.string(), largest));
  if (format.unit == LengthUnit::kMillimetre && !set.poses.empty() && largest < 0.02)
    set.warnings.push_back(fmt::format("{}: every translation is under {:.1f} mm; if the file is in metres, say so "
                                       "(pose units m)",
                                       path.string(), largest * 1000));
}

}  // namespace

Result<QuaternionOrder> ParseQuaternionOrder(const std::string& text) {
  if (text == "xyzw") return QuaternionOrder::kXyzw;
  if (text == "wxyz") return QuaternionOrder::kWxyz;
  return Fail(fmt::format("quaternion order '{}': expected xyzw or wxyz", text));
}

Result<LengthUnit> ParseLengthUnit(const std::string& text) {
  if (text == "m") return LengthUnit::kMetre;
  if (text == "mm") return LengthUnit::kMillimetre;
  return Fail(fmt::format("length unit '{}': expected m or mm", text));
}

Result<PoseSet> ReadPoses(const fs::path& path, const PoseFormat& format) {
  std::error_code ec;
  Result<PoseSet> set = [&]() -> Result<PoseSet> {
    if (fs::is_directory(path, ec)) return ReadYamlFolder(path, format);
    GRASPKIT_TRY(const std::string text, ReadFile(path));
    const std::string ext = LowerExtension(path);
    if (ext == ".csv" || ext == ".txt") return ReadCsv(text, path, format);
    if (ext == ".json") return ReadJson(text, path, format);
    if (ext == ".yaml" || ext == ".yml") return ReadYamlList(text, path, format);
    return Fail("unknown pose file type (expected a folder of .yaml files, .yaml, .csv or .json)", path);
  }();
  if (set) CheckUnits(format, path, *set);
  return set;
}

}  // namespace graspkit::calib
