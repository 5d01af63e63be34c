// SPDX-License-Identifier: MIT
#include "depth/json_geometry.h"

#include <cmath>

namespace graspkit::depth {

double Rounded(double v, double step) {
  // Divided by the exact integer 1 / step: the nearest double to the decimal, which JSON
  // then prints as that decimal.
  const double inverse = std::round(1.0 / step);
  const double r = std::round(v * inverse) / inverse;
  return r == 0 ? 0.0 : r;  // no -0 in files
}

nlohmann::ordered_json VectorJson(const Eigen::Vector3d& v, double step) {
  return nlohmann::ordered_json::array({Rounded(v.x(), step), Rounded(v.y(), step), Rounded(v.z(), step)});
}

nlohmann::ordered_json PixelJson(const Eigen::Vector2d& v) {
  return nlohmann::ordered_json::array({Rounded(v.x(), 1e-4), Rounded(v.y(), 1e-4)});
}

nlohmann::ordered_json MatrixJson(const Eigen::Isometry3d& t) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  const Eigen::Matrix4d m = t.matrix();
  for (int r = 0; r < 4; ++r)
    rows.push_back({Rounded(m(r, 0)), Rounded(m(r, 1)), Rounded(m(r, 2)), Rounded(m(r, 3))});
  return rows;
}

Result<double> NumberFrom(const nlohmann::json& node, const std::string& path, const std::string& where) {
  if (!node.is_number()) return Fail("expected a number", path, where);
  const double v = node.get<double>();
  if (!std::isfinite(v)) return Fail("expected a finite number", path, where);
  return v;
}

Result<Eigen::Vector3d> VectorFrom(const nlohmann::json& node, const std::string& path, const std::string& where) {
  if (!node.is_array() || node.size() != 3) return Fail("expected [x, y, z]", path, where);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    GRASPKIT_TRY(v[i], NumberFrom(node[i], path, where + "[" + std::to_string(i) + "]"));
  }
  return v;
}

}  // namespace graspkit::depth
