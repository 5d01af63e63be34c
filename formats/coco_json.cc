// SPDX-License-Identifier: MIT
#include "formats/coco_json.h"

#include <fmt/format.h>

#include "core/rle.h"

namespace graspkit::formats::coco {

using json::ValueReader;
using json::element;
using json::Path;

Result<Box> ReadBox(const ValueReader& doc, const element& value, const Path& path) {
  GRASPKIT_TRY(json::array items, doc.Array(value, path));
  if (items.size() != 4) return doc.Fail(path, fmt::format("expected [x, y, width, height], found {} numbers", items.size()));
  double v[4];
  size_t i = 0;
  for (element item : items) {
    GRASPKIT_TRY(v[i], doc.Number(item, path.Index(i)));
    ++i;
  }
  if (!(v[2] > 0 && v[3] > 0))
    return doc.Fail(path, fmt::format("box has zero or negative size (width {}, height {})", v[2], v[3]));
  return Box{v[0], v[1], v[0] + v[2], v[1] + v[3]};
}

namespace {

Result<Polygon> ReadPolygons(const ValueReader& doc, const json::array& rings, const Path& path, Report& report) {
  Polygon polygon;
  polygon.rings.reserve(rings.size());
  size_t r = 0;
  for (element ring_value : rings) {
    const Path ring_path = path.Index(r++);
    GRASPKIT_TRY(json::array coords, doc.Array(ring_value, ring_path));
    const size_t n = coords.size();
    if (n == 0 || n % 2 != 0)
      return doc.Fail(ring_path, fmt::format("a polygon needs pairs of coordinates [x1, y1, ...], found {} numbers", n));
    if (n < 6) report.Count("COCO polygon rings with fewer than 3 points (kept as they are)");
    std::vector<Point>& ring = polygon.rings.emplace_back();
    ring.reserve(n / 2);
    size_t i = 0;
    double x = 0;
    for (element c : coords) {
      GRASPKIT_TRY(const double v, doc.Number(c, ring_path.Index(i)));
      if (i % 2 == 0) x = v;
      else ring.emplace_back(x, v);
      ++i;
    }
  }
  return polygon;
}

Result<Mask> ReadRle(const ValueReader& doc, const json::object& fields, const Path& path, int width, int height,
                     Report& report) {
  element counts_value, size_value;
  if (fields["counts"].get(counts_value)) return doc.Fail(path, "RLE segmentation without \"counts\"");
  if (fields["size"].get(size_value)) return doc.Fail(path, "RLE segmentation without \"size\"");
  const Path size_path = path.Key("size");
  GRASPKIT_TRY(json::array size, doc.Array(size_value, size_path));
  if (size.size() != 2) return doc.Fail(size_path, "expected [height, width]");
  GRASPKIT_TRY(const int64_t h, doc.Integer(size.at(0).value_unsafe(), size_path.Index(0)));
  GRASPKIT_TRY(const int64_t w, doc.Integer(size.at(1).value_unsafe(), size_path.Index(1)));
  if (h < 0 || w < 0 || h > (1 << 30) || w > (1 << 30)) return doc.Fail(size_path, fmt::format("bad mask size [{}, {}]", h, w));
  // pycocotools keeps such a mask at its own size (its IoU with masks of another size is
  // -1, never a match); so does graspkit, and says so.
  if (width > 0 && height > 0 && (h != height || w != width))
    report.Count("RLE masks whose size differs from their image's (kept at their own size: IoU -1 against masks of "
                 "another size, as pycocotools)");
  const Path counts_path = path.Key("counts");
  std::string_view compressed;
  if (!counts_value.get_string().get(compressed)) {
    auto mask = rle::Decompress(std::string(compressed), static_cast<int>(h), static_cast<int>(w));
    if (!mask) return doc.Fail(counts_path, mask.error().message);
    return std::move(*mask);
  }
  GRASPKIT_TRY(json::array runs, doc.Array(counts_value, counts_path));
  Mask mask{static_cast<int>(h), static_cast<int>(w), {}};
  mask.counts.reserve(runs.size());
  size_t i = 0;
  for (element run : runs) {
    GRASPKIT_TRY(const int64_t n, doc.Integer(run, counts_path.Index(i)));
    if (n < 0 || n > UINT32_MAX) return doc.Fail(counts_path.Index(i), fmt::format("bad run length {}", n));
    mask.counts.push_back(static_cast<uint32_t>(n));
    ++i;
  }
  if (auto valid = rle::Validate(mask); !valid) return doc.Fail(counts_path, valid.error().message);
  return mask;
}

}  // namespace

Result<std::optional<Geometry>> ReadSegmentation(const ValueReader& doc, const element& value, const Path& path,
                                                 int width, int height, Report& report) {
  json::array rings;
  if (!value.get_array().get(rings)) {
    if (rings.size() == 0) return std::optional<Geometry>();
    GRASPKIT_TRY(Polygon polygon, ReadPolygons(doc, rings, path, report));
    return std::optional<Geometry>(std::move(polygon));
  }
  json::object fields;
  if (value.get_object().get(fields)) return doc.WrongType(value, path, "a list of polygons or an RLE object");
  GRASPKIT_TRY(Mask mask, ReadRle(doc, fields, path, width, height, report));
  return std::optional<Geometry>(std::move(mask));
}

Result<PointSet> ReadKeypoints(const ValueReader& doc, const element& value, const Path& path, bool any_third_value,
                               std::vector<double>* scores) {
  GRASPKIT_TRY(json::array items, doc.Array(value, path));
  if (items.size() % 3 != 0)
    return doc.Fail(path, fmt::format("keypoints come in triples [x, y, v, ...], found {} numbers", items.size()));
  PointSet points;
  points.points.reserve(items.size() / 3);
  std::vector<double> third;
  third.reserve(items.size() / 3);
  size_t i = 0;
  double xy[2] = {0, 0};
  for (element item : items) {
    GRASPKIT_TRY(const double v, doc.Number(item, path.Index(i)));
    if (i % 3 < 2) {
      xy[i % 3] = v;
    } else {
      points.points.emplace_back(xy[0], xy[1]);
      third.push_back(v);
    }
    ++i;
  }
  bool all_flags = true;
  for (double v : third) all_flags = all_flags && (v == 0 || v == 1 || v == 2);
  if (!all_flags && !any_third_value) {
    for (size_t k = 0; k < third.size(); ++k)
      if (!(third[k] == 0 || third[k] == 1 || third[k] == 2))
        return doc.Fail(path.Index(3 * k + 2), fmt::format("keypoint visibility must be 0, 1 or 2, found {}", third[k]));
  }
  if (all_flags) {
    points.visibility.reserve(third.size());
    for (double v : third) points.visibility.push_back(static_cast<int>(v));
  } else if (scores) {
    *scores = std::move(third);
  }
  return points;
}

nlohmann::json BoxJson(const Box& box) { return {box.x0, box.y0, box.Width(), box.Height()}; }

nlohmann::json PolygonJson(const Polygon& polygon) {
  nlohmann::json rings = nlohmann::json::array();
  for (const std::vector<Point>& ring : polygon.rings) {
    nlohmann::json coords = nlohmann::json::array();
    coords.get_ref<nlohmann::json::array_t&>().reserve(2 * ring.size());
    for (const Point& p : ring) {
      coords.push_back(p.x);
      coords.push_back(p.y);
    }
    rings.push_back(std::move(coords));
  }
  return rings;
}

nlohmann::json RleJson(const Mask& mask, bool compressed) {
  nlohmann::json out = nlohmann::json::object();
  out["size"] = {mask.height, mask.width};
  if (compressed) out["counts"] = rle::Compress(mask);
  else out["counts"] = mask.counts;
  return out;
}

nlohmann::json KeypointsJson(const PointSet& keypoints, const std::vector<double>* scores) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < keypoints.points.size(); ++i) {
    out.push_back(keypoints.points[i].x);
    out.push_back(keypoints.points[i].y);
    if (scores && i < scores->size()) out.push_back((*scores)[i]);
    else if (i < keypoints.visibility.size()) out.push_back(keypoints.visibility[i]);
    else out.push_back(2);
  }
  return out;
}

}  // namespace graspkit::formats::coco
