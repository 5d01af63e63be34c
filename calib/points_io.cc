// SPDX-License-Identifier: MIT
#include "calib/points_io.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "calib/json_parse.h"
#include "core/files.h"
#include "core/json_text.h"

namespace graspkit::calib {
namespace {

namespace fs = std::filesystem;

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\"");
  const size_t b = s.find_last_not_of(" \t\r\"");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

Status Add(PointSet& set, std::string name, const Eigen::Vector3d& p, double scale, const std::string& path,
           const std::string& where) {
  if (!p.allFinite()) return Fail("a coordinate is not a finite number", path, where);
  set.named = set.named && !name.empty();
  set.names.push_back(std::move(name));
  set.points_m.push_back(p * scale);
  return {};
}

Result<PointSet> ReadCsv(const std::string& text, const fs::path& path, double scale) {
  PointSet set;
  set.named = true;
  std::stringstream ss(text);
  std::string line;
  int number = 0;
  int name_col = -1, x_col = -1;
  bool header_done = false;
  while (std::getline(ss, line)) {
    ++number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(Trim(field));
    const std::string where = fmt::format("line {}", number);
    if (!header_done && std::find(f.begin(), f.end(), "x") != f.end()) {
      for (size_t c = 0; c < f.size(); ++c) {
        if (f[c] == "name") name_col = static_cast<int>(c);
        if (f[c] == "x") x_col = static_cast<int>(c);
      }
      header_done = true;
      continue;
    }
    header_done = true;
    if (x_col < 0) {
      if (f.size() != 3 && f.size() != 4)
        return Fail(fmt::format("{} fields; expected [name,] x, y, z", f.size()), path, where);
      x_col = f.size() == 4 ? 1 : 0;
      name_col = f.size() == 4 ? 0 : -1;
    }
    if (static_cast<int>(f.size()) < x_col + 3)
      return Fail(fmt::format("{} fields; expected [name,] x, y, z", f.size()), path, where);
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
      if (!ParseWholeNumber(f[x_col + k], p[k]))
        return Fail(fmt::format("'{}' is not a number", f[x_col + k]), path,
                    fmt::format("line {}, column {}", number, x_col + k + 1));
    GRASPKIT_RETURN_IF_ERROR(Add(set, name_col >= 0 ? f[name_col] : "", p, scale, path.string(), where));
  }
  if (set.points_m.empty()) return Fail("no points in the file", path);
  return set;
}

Result<nlohmann::json> LoadTree(const std::string& text, const fs::path& path) {
  if (LowerExtension(path) == ".json") {
    return ParseJsonText(text, path);
  }
  try {
    return YamlToJson(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    return Fail(e.msg, path, fmt::format("line {}", e.mark.line + 1));
  }
}

Result<double> TreeNumber(const nlohmann::json& v, const std::string& path, const std::string& where) {
  if (v.is_number()) return v.get<double>();
  if (v.is_null()) return std::nan("");
  return Fail(fmt::format("{} is not a number", JsonText(v)), path, where);
}

Result<PointSet> ReadTree(const nlohmann::json& root_in, const fs::path& path, double scale) {
  nlohmann::json root = root_in;
  std::string prefix = "$";
  if (root.is_object() && root.contains("points")) {
    root = root["points"];
    prefix = "$.points";
  }
  if (!root.is_array()) return Fail("expected a list of points (or points: [...])", path, "$");
  PointSet set;
  set.named = true;
  for (size_t k = 0; k < root.size(); ++k) {
    const std::string where = fmt::format("{}[{}]", prefix, k);
    const nlohmann::json& item = root[k];
    Eigen::Vector3d p;
    std::string name;
    if (item.is_array() && item.size() == 3) {
      for (int c = 0; c < 3; ++c) {
        GRASPKIT_TRY(p[c], TreeNumber(item[c], path.string(), fmt::format("{}[{}]", where, c)));
      }
    } else if (item.is_object()) {
      const char* keys[3] = {"x", "y", "z"};
      for (int c = 0; c < 3; ++c) {
        if (!item.contains(keys[c])) return Fail(fmt::format("missing key '{}'", keys[c]), path, where);
        GRASPKIT_TRY(p[c], TreeNumber(item[keys[c]], path.string(), fmt::format("{}.{}", where, keys[c])));
      }
      if (item.contains("name")) name = item["name"].is_string() ? item["name"].get<std::string>() : JsonText(item["name"]);
    } else {
      return Fail("a point must be [x, y, z] or {name, x, y, z}", path, where);
    }
    GRASPKIT_RETURN_IF_ERROR(Add(set, name, p, scale, path.string(), where));
  }
  if (set.points_m.empty()) return Fail("no points in the file", path, "$");
  return set;
}

}  // namespace

Result<PointSet> ReadPoints(const fs::path& path, LengthUnit unit) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  const double scale = unit == LengthUnit::kMillimetre ? 1e-3 : 1.0;
  const std::string ext = LowerExtension(path);
  if (ext == ".csv" || ext == ".txt") return ReadCsv(text, path, scale);
  if (ext != ".json" && ext != ".yaml" && ext != ".yml")
    return Fail("unknown point file type (expected .csv, .json or .yaml)", path);
  GRASPKIT_TRY(const nlohmann::json tree, LoadTree(text, path));
  return ReadTree(tree, path, scale);
}

std::string PointsCsv(const PointSet& points, LengthUnit unit) {
  const double scale = unit == LengthUnit::kMillimetre ? 1e3 : 1.0;
  std::string out = "name,x,y,z\n";
  for (size_t k = 0; k < points.points_m.size(); ++k) {
    const Eigen::Vector3d p = points.points_m[k] * scale;
    out += fmt::format("{},{},{},{}\n", points.names[k].empty() ? std::to_string(k) : points.names[k], p.x(), p.y(), p.z());
  }
  return out;
}

Result<NamedTransform> ReadTransform(const fs::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  GRASPKIT_TRY(nlohmann::json root, LoadTree(text, path));
  if (root.is_object() && root.contains("result") && root["result"].is_object()) root = root["result"];  // --json output
  if (!root.is_object()) return Fail("expected a map describing a transform", path, "$");
  NamedTransform out;
  nlohmann::json node = root;
  std::string where = "$";
  if (root.contains("transform") && root["transform"].is_string()) {
    out.name = root["transform"].get<std::string>();
    if (!root.contains(out.name)) return Fail(fmt::format("names transform '{}' but has no '{}'", out.name, out.name), path, "$");
    node = root[out.name];
    where = "$." + out.name;
  } else if (root.contains("transformation")) {
    node = root["transformation"];
    where = "$.transformation";
  }
  if (node.contains("matrix")) {
    const nlohmann::json& m = node["matrix"];
    const bool rows = m.is_array() && m.size() == 4 && std::all_of(m.begin(), m.end(), [](const nlohmann::json& r) {
                        return r.is_array() && r.size() == 4;
                      });
    const bool flat = m.is_array() && m.size() == 16;
    if (!rows && !flat) return Fail("matrix must be 4 x 4 (rows) or 16 numbers, row-major", path, where + ".matrix");
    Eigen::Matrix4d matrix;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        const nlohmann::json& v = rows ? m[r][c] : m[4 * r + c];
        GRASPKIT_TRY(matrix(r, c), TreeNumber(v, path.string(), fmt::format("{}.matrix[{}][{}]", where, r, c)));
      }
    const Eigen::Matrix3d rotation = matrix.topLeftCorner<3, 3>();
    if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || rotation.determinant() < 0)
      return Fail("matrix's 3 x 3 part is not a rotation", path, where + ".matrix");
    if ((matrix.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
      return Fail("matrix's last row is not 0 0 0 1", path, where + ".matrix");
    out.parent_from_child = MakeRigid(rotation, matrix.topRightCorner<3, 1>());
    return out;
  }
  const char* keys[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  double v[7];
  for (int k = 0; k < 7; ++k) {
    if (!node.contains(keys[k]))
      return Fail("no matrix and no x, y, z, qx, qy, qz, qw (missing '" + std::string(keys[k]) + "')", path, where);
    GRASPKIT_TRY(v[k], TreeNumber(node[keys[k]], path.string(), where + "." + keys[k]));
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (!std::isfinite(q.norm()) || std::abs(q.norm() - 1.0) > 1e-3)
    return Fail(fmt::format("quaternion has norm {:.6g}, not 1", q.norm()), path, where);
  out.parent_from_child = MakeRigid(q, Eigen::Vector3d(v[0], v[1], v[2]));
  return out;
}

}  // namespace graspkit::calib
