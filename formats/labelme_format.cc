// SPDX-License-Identifier: MIT
// Writing one LabelMe file (formats/labelme.h).
#include "formats/labelme_format.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/geometry_ops.h"
#include "core/image_codecs.h"
#include "core/rle.h"
#include "formats/base64.h"
#include "formats/derive.h"
#include "formats/labelme_keys.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kDefaultVersion = "5.5.0";

using labelme::IsOneOf;
using labelme::kFlagFields;
using labelme::kShapeKeys;
using labelme::kTopKeys;

bool IsArea(const Geometry& g) {
  const GeometryKind k = KindOf(g);
  return k != GeometryKind::kPolyline && k != GeometryKind::kPointSet;
}

ordered_json PointsJson(const std::vector<Point>& points) {
  ordered_json out = ordered_json::array();
  for (const Point& p : points) out.push_back({p.x, p.y});
  return out;
}

// LabelMe flags are str -> bool; values that came through other formats as text are
// turned back ("true"/"1"), others dropped (counted).
json BoolFlags(const json& flags, Report& report) {
  json out = json::object();
  if (!flags.is_object()) return out;
  for (const auto& [name, value] : flags.items()) {
    if (value.is_boolean()) {
      out[name] = value;
    } else if (value == "true" || value == "1" || value == 1) {
      out[name] = true;
    } else if (value == "false" || value == "0" || value == 0) {
      out[name] = false;
    } else {
      report.Count("LabelMe flags that are not true/false dropped");
    }
  }
  return out;
}

// One shape as labelme writes it, with the object's flags, description and extra keys.
class ShapeWriter {
 public:
  ShapeWriter(const Object& object, const std::string& label, std::optional<int> group_id, Report& report)
      : object_(object), label_(label), group_id_(group_id), report_(report) {}

  ordered_json Make(const std::string& type, ordered_json points, const Attributes& attributes) const {
    ordered_json shape;
    shape["label"] = label_;
    shape["points"] = std::move(points);
    shape["group_id"] = group_id_ ? ordered_json(*group_id_) : ordered_json(nullptr);
    auto description = attributes.find("description");
    shape["description"] = description != attributes.end() && description->second.is_string()
                               ? description->second
                               : json("");
    shape["shape_type"] = type;
    json flags = attributes.count("flags") ? BoolFlags(attributes.at("flags"), report_) : json::object();
    for (const labelme::FlagField& f : kFlagFields) {
      if (object_.*f.field) {
        flags[f.name] = true;
      } else {
        flags.erase(f.name);
      }
    }
    shape["flags"] = flags;
    if (object_.score) shape["score"] = *object_.score;
    if (object_.track_id) shape["track_id"] = *object_.track_id;
    for (const auto& [key, value] : attributes) {
      if (IsPrivateHintKey(key)) continue;
      if (IsOneOf(key, kShapeKeys)) {
        if (key != "description" && key != "flags") report_.Count("LabelMe shape keys already in use dropped");
        continue;
      }
      shape[key] = value;
    }
    return shape;
  }

 private:
  const Object& object_;
  const std::string& label_;
  std::optional<int> group_id_;
  Report& report_;
};

std::string HintType(const Attributes& attributes) {
  auto it = attributes.find("labelme:shape_type");
  return it != attributes.end() && it->second.is_string() ? it->second.get<std::string>() : "";
}

// A ring written back as the shape it was read from (labelme:parts), else a polygon.
std::pair<std::string, ordered_json> RingShape(const std::vector<Point>& ring, const std::string& type) {
  if (type == "rectangle" && ring.size() == 4) {
    const Box b = BoundingBox(ring);
    return {type, PointsJson({{b.x0, b.y0}, {b.x1, b.y1}})};
  }
  if (type == "oriented_rectangle" && ring.size() == 4) return {type, PointsJson(ring)};
  if (type == "circle" && ring.size() == static_cast<size_t>(kCirclePolygonVertices)) {
    Point centre(0, 0);
    for (const Point& p : ring) centre += p;
    centre *= 1.0 / static_cast<double>(ring.size());
    return {type, PointsJson({centre, centre + Point(cv::norm(ring[0] - centre), 0)})};
  }
  return {"polygon", PointsJson(ring)};
}

Result<ordered_json> MaskShape(const Mask& mask, const ShapeWriter& writer, const Attributes& attributes) {
  const Box extent = rle::BoundingBox(mask);
  const cv::Mat dense = rle::Decode(mask);
  const cv::Rect crop(static_cast<int>(extent.x0), static_cast<int>(extent.y0), static_cast<int>(extent.Width()),
                      static_cast<int>(extent.Height()));
  if (crop.area() <= 0) return Fail("empty mask");
  const cv::Mat patch = dense(crop) * 255;
  std::vector<uchar> png;
  EncodeImage(".png", patch, png);
  ordered_json shape = writer.Make(
      "mask", PointsJson({{extent.x0, extent.y0}, {extent.x1 - 1, extent.y1 - 1}}), attributes);
  shape["mask"] = EncodeBase64(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  return shape;
}

// Group ids for objects that need one: multi-ring polygons, and area objects whose
// (label, group_id) another area object already uses (LabelMe would merge them).
class GroupIds {
 public:
  explicit GroupIds(const Sample& sample) {
    for (const Object& o : sample.objects)
      if (o.group_id) next_ = std::max(next_, *o.group_id + 1);
  }
  std::optional<int> For(const Object& o, bool needs_one, Report& report) {
    if (!IsArea(o.geometry)) return o.group_id;
    if (o.group_id && used_.insert({o.category_id, *o.group_id}).second) return o.group_id;
    if (!o.group_id && !needs_one) return std::nullopt;
    if (o.group_id) report.Count("objects given a fresh LabelMe group_id (LabelMe would merge them with another)");
    used_.insert({o.category_id, next_});
    return next_++;
  }

 private:
  int next_ = 1;
  std::set<std::pair<int, int>> used_;
};

}  // namespace

ordered_json FormatLabelMe(const Sample& sample, const Dataset& dataset, const LabelMeImage& image,
                           Report& report) {
  ordered_json out;
  auto version = sample.attributes.find("labelme:version");
  out["version"] = version != sample.attributes.end() ? version->second : json(kDefaultVersion);
  out["flags"] = sample.attributes.count("flags") ? BoolFlags(sample.attributes.at("flags"), report) : json::object();
  ordered_json shapes = ordered_json::array();
  GroupIds group_ids(sample);
  for (const Object& o : sample.objects) {
    const std::string label = dataset.CategoryName(o.category_id);
    const Polygon* polygon = std::get_if<Polygon>(&o.geometry);
    const bool multi = polygon && polygon->rings.size() > 1;
    const ShapeWriter writer(o, label, group_ids.For(o, multi, report), report);
    const std::string hint = HintType(o.attributes);
    std::visit(
        [&](const auto& g) {
          using T = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<T, Box>) {
            shapes.push_back(writer.Make("rectangle", PointsJson({{g.x0, g.y0}, {g.x1, g.y1}}), o.attributes));
          } else if constexpr (std::is_same_v<T, RotatedBox>) {
            const auto c = Corners(g);
            shapes.push_back(writer.Make("oriented_rectangle", PointsJson({c.begin(), c.end()}), o.attributes));
          } else if constexpr (std::is_same_v<T, Polygon>) {
            auto parts = o.attributes.find("labelme:parts");
            const bool has_parts = parts != o.attributes.end() && parts->second.is_array() &&
                                   parts->second.size() == g.rings.size();
            for (size_t k = 0; k < g.rings.size(); ++k) {
              std::string type = g.rings.size() == 1 && hint == "oriented_rectangle" ? hint : "polygon";
              const Attributes* attributes = &o.attributes;
              Attributes part_attributes;
              if (has_parts) {
                const json& part = parts->second[k];
                type = part.value("shape_type", "polygon");
                if (part.contains("attributes")) part_attributes = part["attributes"].get<Attributes>();
                attributes = &part_attributes;
              }
              auto [written_type, points] = RingShape(g.rings[k], type);
              shapes.push_back(writer.Make(written_type, std::move(points), *attributes));
            }
          } else if constexpr (std::is_same_v<T, Mask>) {
            Result<ordered_json> shape = MaskShape(g, writer, o.attributes);
            if (shape) {
              shapes.push_back(std::move(*shape));
            } else {
              report.Count("empty masks dropped (LabelMe cannot hold them)");
            }
          } else if constexpr (std::is_same_v<T, Polyline>) {
            const std::string type = g.points.size() == 2 && hint != "linestrip" ? "line" : "linestrip";
            shapes.push_back(writer.Make(type, PointsJson(g.points), o.attributes));
          } else if constexpr (std::is_same_v<T, PointSet>) {
            const std::string type = g.points.size() == 1 && hint != "points" ? "point" : "points";
            if (!g.visibility.empty()) report.Count("point visibility flags dropped (not representable in LabelMe)");
            shapes.push_back(writer.Make(type, PointsJson(g.points), o.attributes));
          } else if constexpr (std::is_same_v<T, Circle>) {
            const Point rim = g.centre + Point(g.radius, 0);
            shapes.push_back(writer.Make("circle", PointsJson({g.centre, rim}), o.attributes));
          } else {
            static_assert(std::is_same_v<T, Grasp>);
            report.Count("grasps not representable in LabelMe: dropped");
          }
        },
        o.geometry);
  }
  out["shapes"] = std::move(shapes);
  out["imagePath"] = image.image_path;
  out["imageData"] = image.image_data ? ordered_json(*image.image_data) : ordered_json(nullptr);
  out["imageHeight"] = sample.height > 0 ? ordered_json(sample.height) : ordered_json(nullptr);
  out["imageWidth"] = sample.width > 0 ? ordered_json(sample.width) : ordered_json(nullptr);
  if (!sample.split.empty()) out["split"] = sample.split;
  for (const auto& [key, value] : sample.attributes) {
    if (IsPrivateHintKey(key) || key == "flags") continue;
    if (IsOneOf(key, kTopKeys)) {
      report.Count("LabelMe top-level keys already in use dropped");
      continue;
    }
    out[key] = value;
  }
  return out;
}

}  // namespace graspkit::formats
