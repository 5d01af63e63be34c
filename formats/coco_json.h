// SPDX-License-Identifier: MIT
// The COCO values the instances and the results files share (bbox, segmentation,
// keypoints), read from simdjson with JSON-path errors and written as nlohmann json.
// Private to formats/.
#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.h"
#include "core/report.h"
#include "formats/json_input.h"

namespace graspkit::formats {

// COCO's own bookkeeping kept for its writer as private hints (formats/derive.h), so that
// other formats neither write them nor count them as lost: the annotation id, and an empty
// "segmentation": [] list.
inline constexpr const char* kCocoIdHint = "coco:id";
inline constexpr const char* kCocoEmptySegmentationHint = "coco:empty_segmentation";

}  // namespace graspkit::formats

namespace graspkit::formats::coco {

// [x, y, w, h] with w > 0 and h > 0.
Result<Box> ReadBox(const json::ValueReader& doc, const json::element& value, const json::Path& path);

// Polygons (a list of [x1, y1, ...] rings) or RLE ({"counts": string or integers,
// "size": [h, w]}); nullopt for an empty list. `width`/`height` are the image's (0 when
// unknown): an RLE of another size is kept at its own size and counted in `report`, as
// are rings of fewer than 3 points.
Result<std::optional<Geometry>> ReadSegmentation(const json::ValueReader& doc, const json::element& value,
                                                 const json::Path& path, int width, int height, Report& report);

// [x1, y1, v1, ...]; v must be 0, 1 or 2 unless `any_third_value`, in which case a list of
// third values that are not all such flags goes to `scores` (results files put keypoint
// confidences there) and visibility stays empty.
Result<PointSet> ReadKeypoints(const json::ValueReader& doc, const json::element& value, const json::Path& path,
                               bool any_third_value, std::vector<double>* scores);

nlohmann::json BoxJson(const Box& box);
nlohmann::json PolygonJson(const Polygon& polygon);
nlohmann::json RleJson(const Mask& mask, bool compressed);
nlohmann::json KeypointsJson(const PointSet& keypoints, const std::vector<double>* scores);

}  // namespace graspkit::formats::coco
