// SPDX-License-Identifier: MIT
// The pixels of a labelled or detected object, whatever its geometry: a mask's own
// pixels (read from its runs, without decoding the whole image), a polygon's raster, or
// the pixels whose centres lie inside a box or rotated box. A rotated box also gives the
// gripper's closing direction (across its long side).
#pragma once

#include <optional>

#include "core/dataset.h"
#include "depth/grasp_estimate.h"

namespace graspkit::depth {

// Pixels in row-major order. Empty when the geometry has no area (points, polylines,
// grasps).
std::optional<ObjectRegion> RegionOf(const Geometry& geometry, int width, int height);

}  // namespace graspkit::depth
