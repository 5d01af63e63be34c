// SPDX-License-Identifier: MIT
// Vectors and poses in graspkit's depth JSON files (truth.json, grasps.json): numbers
// rounded to the nanometre so that files are stable and readable, read back with the
// JSON path in every error.
#pragma once

#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace graspkit::depth {

double Rounded(double v, double step = 1e-9);
nlohmann::ordered_json VectorJson(const Eigen::Vector3d& v, double step = 1e-9);
nlohmann::ordered_json PixelJson(const Eigen::Vector2d& v);
nlohmann::ordered_json MatrixJson(const Eigen::Isometry3d& t);

Result<Eigen::Vector3d> VectorFrom(const nlohmann::json& node, const std::string& path, const std::string& where);
Result<double> NumberFrom(const nlohmann::json& node, const std::string& path, const std::string& where);

}  // namespace graspkit::depth
