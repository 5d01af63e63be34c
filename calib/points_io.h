// SPDX-License-Identifier: MIT
// 3-D point files and transform files, for `calib points` and `calib apply`.
//
// Points (units are an option, never guessed):
//   - CSV: one point per line, `x, y, z` or `name, x, y, z`; an optional header names the
//     columns (name, x, y, z); `#` starts a comment line;
//   - JSON: a list (or {"points": [...]}) of [x, y, z] or {"name": .., "x": .., "y": .., "z": ..};
//   - YAML: the same shapes as JSON.
// Transforms: graspkit's own result files (YAML or JSON naming `transform: a_from_b` with a
// `matrix`), a map with `matrix` (4 x 4, row-major, metres), easy_handeye's
// `transformation: {x, y, z, qx, qy, qz, qw}`, or a bare {x, y, z, qx, qy, qz, qw}.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/pose_io.h"
#include "calib/transform.h"
#include "core/error.h"

namespace graspkit::calib {

struct PointSet {
  std::vector<std::string> names;  // one per point; empty strings when unnamed
  std::vector<Eigen::Vector3d> points_m;
  bool named = false;              // every point has a name
};

Result<PointSet> ReadPoints(const std::filesystem::path& path, LengthUnit unit);

// Writes `name, x, y, z` lines (with a header) in `unit`.
std::string PointsCsv(const PointSet& points, LengthUnit unit);

struct NamedTransform {
  Rigid parent_from_child;
  std::string name;  // e.g. "base_from_camera"; "" when the file does not say
};

Result<NamedTransform> ReadTransform(const std::filesystem::path& path);

}  // namespace graspkit::calib
