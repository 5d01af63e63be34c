// SPDX-License-Identifier: MIT
#include "formats/sample_json.h"

#include <optional>

#include <fmt/format.h>

#include "formats/json_support.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kSampleSchema = "graspkit-sample/1";

ordered_json PointJson(const Point& p) { return ordered_json::array({p.x, p.y}); }

ordered_json PointsJson(const std::vector<Point>& points) {
  ordered_json out = ordered_json::array();
  for (const Point& p : points) out.push_back(PointJson(p));
  return out;
}

// A value carried as nlohmann::json, as ordered_json (no conversion between the two exists).
ordered_json Ordered(const json& value) {
  switch (value.type()) {
    case json::value_t::object: {
      ordered_json out = ordered_json::object();
      for (const auto& [key, item] : value.items()) out[key] = Ordered(item);
      return out;
    }
    case json::value_t::array: {
      ordered_json out = ordered_json::array();
      for (const json& item : value) out.push_back(Ordered(item));
      return out;
    }
    case json::value_t::string: return value.get<std::string>();
    case json::value_t::boolean: return value.get<bool>();
    case json::value_t::number_integer: return value.get<int64_t>();
    case json::value_t::number_unsigned: return value.get<uint64_t>();
    case json::value_t::number_float: return value.get<double>();
    default: return nullptr;  // null (binary values never come from a parser)
  }
}


ordered_json GraspJson(const Grasp& g) {
  return {{"cx", g.cx}, {"cy", g.cy}, {"opening", g.opening}, {"jaw", g.jaw}, {"angle_rad", g.angle_rad}};
}

ordered_json GeometryJson(const Geometry& geometry) {
  ordered_json out;
  out["type"] = KindName(KindOf(geometry));
  std::visit(
      [&](const auto& g) {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, Box>) {
          out["x0"] = g.x0, out["y0"] = g.y0, out["x1"] = g.x1, out["y1"] = g.y1;
        } else if constexpr (std::is_same_v<T, RotatedBox>) {
          out["cx"] = g.cx, out["cy"] = g.cy, out["w"] = g.w, out["h"] = g.h, out["angle_rad"] = g.angle_rad;
        } else if constexpr (std::is_same_v<T, Polygon>) {
          ordered_json rings = ordered_json::array();
          for (const auto& ring : g.rings) rings.push_back(PointsJson(ring));
          out["rings"] = std::move(rings);
        } else if constexpr (std::is_same_v<T, Mask>) {
          out["size"] = {g.height, g.width};
          out["counts"] = g.counts;
        } else if constexpr (std::is_same_v<T, Polyline>) {
          out["points"] = PointsJson(g.points);
        } else if constexpr (std::is_same_v<T, PointSet>) {
          out["points"] = PointsJson(g.points);
          if (!g.visibility.empty()) out["visibility"] = g.visibility;
        } else if constexpr (std::is_same_v<T, Circle>) {
          out["centre"] = PointJson(g.centre);
          out["radius"] = g.radius;
        } else {
          static_assert(std::is_same_v<T, Grasp>);
          const ordered_json grasp = GraspJson(g);  // kept alive: items() refers to it
          for (const auto& [key, value] : grasp.items()) out[key] = value;
        }
      },
      geometry);
  return out;
}

ordered_json ObjectJson(const Object& o, const Dataset& header) {
  ordered_json out;
  out["category_id"] = o.category_id;
  out["category"] = header.CategoryName(o.category_id);
  out["geometry"] = GeometryJson(o.geometry);
  if (o.bbox) out["bbox"] = {o.bbox->x0, o.bbox->y0, o.bbox->x1, o.bbox->y1};
  if (o.area) out["area"] = *o.area;
  if (o.keypoints) {
    out["keypoints"] = {{"points", PointsJson(o.keypoints->points)}};
    if (!o.keypoints->visibility.empty()) out["keypoints"]["visibility"] = o.keypoints->visibility;
  }
  if (!o.grasps.empty()) {
    ordered_json grasps = ordered_json::array();
    for (const Grasp& g : o.grasps) grasps.push_back(GraspJson(g));
    out["grasps"] = std::move(grasps);
  }
  out["difficult"] = o.difficult;
  out["truncated"] = o.truncated;
  out["occluded"] = o.occluded;
  out["iscrowd"] = o.iscrowd;
  if (o.group_id) out["group_id"] = *o.group_id;
  if (o.track_id) out["track_id"] = *o.track_id;
  if (o.score) out["score"] = *o.score;
  if (!o.attributes.empty()) out["attributes"] = AttributesJson(o.attributes);
  return out;
}


// Typed access to one sample JSON, failing with the tar, the member and the JSON path.
class SampleReader {
 public:
  SampleReader(std::string tar, std::string member) : tar_(std::move(tar)), member_(std::move(member)) {}

  tl::unexpected<graspkit::Error> Fails(const std::string& where, const std::string& message) const {
    return Fail(message, tar_, "member " + member_ + ", " + where);
  }

  Result<const json*> Field(const json& object, const std::string& where, const char* key, bool required) const {
    auto it = object.find(key);
    if (it == object.end() || (!required && it->is_null())) {
      if (required) return Fails(where, std::string("'") + key + "' is missing");
      return static_cast<const json*>(nullptr);
    }
    return &*it;
  }
  Result<double> Number(const json& value, const std::string& where) const {
    GRASPKIT_TRY(const double d, ExpectFinite(value, tar_, "member " + member_ + ", " + where));
    return d;
  }
  Result<double> Number(const json& object, const std::string& where, const char* key) const {
    GRASPKIT_TRY(const json* value, Field(object, where, key, true));
    return Number(*value, JsonKey(where, key));
  }
  Result<int64_t> Integer(const json& value, const std::string& where) const {
    return ExpectInteger(value, tar_, "member " + member_ + ", " + where);
  }
  Result<int> Int(const json& value, const std::string& where) const {
    GRASPKIT_TRY(const int64_t n, Integer(value, where));
    if (n < INT32_MIN || n > INT32_MAX) return Fails(where, fmt::format("{} does not fit in 32 bits", n));
    return static_cast<int>(n);
  }
  Status Type(const json& value, json::value_t type, const std::string& where) const {
    return ExpectType(value, type, tar_, "member " + member_ + ", " + where);
  }
  Result<Point> PointAt(const json& value, const std::string& where) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::array, where));
    if (value.size() != 2) return Fails(where, fmt::format("a point is [x, y], got {} numbers", value.size()));
    GRASPKIT_TRY(const double x, Number(value[0], where + "[0]"));
    GRASPKIT_TRY(const double y, Number(value[1], where + "[1]"));
    return Point(x, y);
  }
  Result<std::vector<Point>> Points(const json& value, const std::string& where) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::array, where));
    std::vector<Point> points;
    points.reserve(value.size());
    for (size_t i = 0; i < value.size(); ++i) {
      GRASPKIT_TRY(const Point p, PointAt(value[i], fmt::format("{}[{}]", where, i)));
      points.push_back(p);
    }
    return points;
  }
  Result<std::vector<int>> Ints(const json& value, const std::string& where) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::array, where));
    std::vector<int> out;
    for (size_t i = 0; i < value.size(); ++i) {
      GRASPKIT_TRY(const int n, Int(value[i], fmt::format("{}[{}]", where, i)));
      out.push_back(n);
    }
    return out;
  }
  Result<Attributes> AttributesAt(const json& value, const std::string& where) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::object, where));
    Attributes out;
    for (const auto& [key, v] : value.items()) out.emplace(key, v);
    return out;
  }
  Result<bool> Flag(const json& object, const std::string& where, const char* key) const {
    GRASPKIT_TRY(const json* value, Field(object, where, key, false));
    if (!value) return false;
    GRASPKIT_RETURN_IF_ERROR(Type(*value, json::value_t::boolean, JsonKey(where, key)));
    return value->get<bool>();
  }
  Result<std::optional<int>> OptionalInt(const json& object, const std::string& where, const char* key) const {
    GRASPKIT_TRY(const json* value, Field(object, where, key, false));
    if (!value) return std::optional<int>();
    GRASPKIT_TRY(const int n, Int(*value, JsonKey(where, key)));
    return std::optional<int>(n);
  }
  Result<std::string> String(const json& object, const std::string& where, const char* key, bool required) const {
    GRASPKIT_TRY(const json* value, Field(object, where, key, required));
    if (!value) return std::string();
    GRASPKIT_RETURN_IF_ERROR(Type(*value, json::value_t::string, JsonKey(where, key)));
    return value->get<std::string>();
  }

  Result<Grasp> GraspAt(const json& value, const std::string& where) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::object, where));
    Grasp g;
    GRASPKIT_TRY(g.cx, Number(value, where, "cx"));
    GRASPKIT_TRY(g.cy, Number(value, where, "cy"));
    GRASPKIT_TRY(g.opening, Number(value, where, "opening"));
    GRASPKIT_TRY(g.jaw, Number(value, where, "jaw"));
    GRASPKIT_TRY(g.angle_rad, Number(value, where, "angle_rad"));
    return g;
  }

  Result<Geometry> GeometryAt(const json& value, const std::string& where) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::object, where));
    GRASPKIT_TRY(const std::string type, String(value, where, "type", true));
    if (type == "box") {
      Box b;
      GRASPKIT_TRY(b.x0, Number(value, where, "x0"));
      GRASPKIT_TRY(b.y0, Number(value, where, "y0"));
      GRASPKIT_TRY(b.x1, Number(value, where, "x1"));
      GRASPKIT_TRY(b.y1, Number(value, where, "y1"));
      return b;
    }
    if (type == "rotated_box") {
      RotatedBox r;
      GRASPKIT_TRY(r.cx, Number(value, where, "cx"));
      GRASPKIT_TRY(r.cy, Number(value, where, "cy"));
      GRASPKIT_TRY(r.w, Number(value, where, "w"));
      GRASPKIT_TRY(r.h, Number(value, where, "h"));
      GRASPKIT_TRY(r.angle_rad, Number(value, where, "angle_rad"));
      return r;
    }
    if (type == "polygon") {
      GRASPKIT_TRY(const json* rings, Field(value, where, "rings", true));
      const std::string at = JsonKey(where, "rings");
      GRASPKIT_RETURN_IF_ERROR(Type(*rings, json::value_t::array, at));
      Polygon p;
      for (size_t i = 0; i < rings->size(); ++i) {
        GRASPKIT_TRY(std::vector<Point> ring, Points((*rings)[i], fmt::format("{}[{}]", at, i)));
        p.rings.push_back(std::move(ring));
      }
      return p;
    }
    if (type == "mask") {
      GRASPKIT_TRY(const json* size, Field(value, where, "size", true));
      GRASPKIT_TRY(const std::vector<int> hw, Ints(*size, JsonKey(where, "size")));
      if (hw.size() != 2 || hw[0] < 0 || hw[1] < 0)
        return Fails(JsonKey(where, "size"), "a mask's size is [height, width], two integers >= 0");
      Mask m;
      m.height = hw[0];
      m.width = hw[1];
      GRASPKIT_TRY(const json* counts, Field(value, where, "counts", true));
      const std::string at = JsonKey(where, "counts");
      GRASPKIT_RETURN_IF_ERROR(Type(*counts, json::value_t::array, at));
      uint64_t total = 0;
      m.counts.reserve(counts->size());
      for (size_t i = 0; i < counts->size(); ++i) {
        GRASPKIT_TRY(const int64_t n, Integer((*counts)[i], fmt::format("{}[{}]", at, i)));
        if (n < 0 || n > UINT32_MAX) return Fails(fmt::format("{}[{}]", at, i), fmt::format("run length {} out of range", n));
        m.counts.push_back(static_cast<uint32_t>(n));
        total += static_cast<uint64_t>(n);
      }
      if (total != static_cast<uint64_t>(m.height) * static_cast<uint64_t>(m.width))
        return Fails(at, fmt::format("the run lengths add up to {}, not height x width = {}", total,
                                     static_cast<uint64_t>(m.height) * static_cast<uint64_t>(m.width)));
      return m;
    }
    if (type == "polyline") {
      GRASPKIT_TRY(const json* points, Field(value, where, "points", true));
      Polyline l;
      GRASPKIT_TRY(l.points, Points(*points, JsonKey(where, "points")));
      return l;
    }
    if (type == "points") {
      GRASPKIT_TRY(const json* points, Field(value, where, "points", true));
      PointSet s;
      GRASPKIT_TRY(s.points, Points(*points, JsonKey(where, "points")));
      GRASPKIT_TRY(const json* visibility, Field(value, where, "visibility", false));
      if (visibility) {
        GRASPKIT_TRY(s.visibility, Ints(*visibility, JsonKey(where, "visibility")));
      }
      return s;
    }
    if (type == "circle") {
      GRASPKIT_TRY(const json* centre, Field(value, where, "centre", true));
      Circle c;
      GRASPKIT_TRY(c.centre, PointAt(*centre, JsonKey(where, "centre")));
      GRASPKIT_TRY(c.radius, Number(value, where, "radius"));
      return c;
    }
    if (type == "grasp") {
      GRASPKIT_TRY(const Grasp g, GraspAt(value, where));
      return g;
    }
    return Fails(JsonKey(where, "type"), "unknown geometry type '" + Printable(type) +
                                             "' (box, rotated_box, polygon, mask, polyline, points, circle, grasp)");
  }

  Result<Object> ObjectAt(const json& value, const std::string& where, std::string& category) const {
    GRASPKIT_RETURN_IF_ERROR(Type(value, json::value_t::object, where));
    Object o;
    GRASPKIT_TRY(const json* id, Field(value, where, "category_id", true));
    GRASPKIT_TRY(o.category_id, Int(*id, JsonKey(where, "category_id")));
    GRASPKIT_TRY(category, String(value, where, "category", true));
    GRASPKIT_TRY(const json* geometry, Field(value, where, "geometry", true));
    GRASPKIT_TRY(o.geometry, GeometryAt(*geometry, JsonKey(where, "geometry")));
    GRASPKIT_TRY(const json* bbox, Field(value, where, "bbox", false));
    if (bbox) {
      const std::string at = JsonKey(where, "bbox");
      GRASPKIT_RETURN_IF_ERROR(Type(*bbox, json::value_t::array, at));
      if (bbox->size() != 4) return Fails(at, "a bbox is [x0, y0, x1, y1]");
      Box b;
      GRASPKIT_TRY(b.x0, Number((*bbox)[0], at + "[0]"));
      GRASPKIT_TRY(b.y0, Number((*bbox)[1], at + "[1]"));
      GRASPKIT_TRY(b.x1, Number((*bbox)[2], at + "[2]"));
      GRASPKIT_TRY(b.y1, Number((*bbox)[3], at + "[3]"));
      o.bbox = b;
    }
    GRASPKIT_TRY(const json* area, Field(value, where, "area", false));
    if (area) {
      GRASPKIT_TRY(o.area, Number(*area, JsonKey(where, "area")));
    }
    GRASPKIT_TRY(const json* keypoints, Field(value, where, "keypoints", false));
    if (keypoints) {
      const std::string at = JsonKey(where, "keypoints");
      GRASPKIT_RETURN_IF_ERROR(Type(*keypoints, json::value_t::object, at));
      PointSet k;
      GRASPKIT_TRY(const json* points, Field(*keypoints, at, "points", true));
      GRASPKIT_TRY(k.points, Points(*points, JsonKey(at, "points")));
      GRASPKIT_TRY(const json* visibility, Field(*keypoints, at, "visibility", false));
      if (visibility) {
        GRASPKIT_TRY(k.visibility, Ints(*visibility, JsonKey(at, "visibility")));
      }
      o.keypoints = std::move(k);
    }
    GRASPKIT_TRY(const json* grasps, Field(value, where, "grasps", false));
    if (grasps) {
      const std::string at = JsonKey(where, "grasps");
      GRASPKIT_RETURN_IF_ERROR(Type(*grasps, json::value_t::array, at));
      for (size_t i = 0; i < grasps->size(); ++i) {
        GRASPKIT_TRY(const Grasp g, GraspAt((*grasps)[i], fmt::format("{}[{}]", at, i)));
        o.grasps.push_back(g);
      }
    }
    GRASPKIT_TRY(o.difficult, Flag(value, where, "difficult"));
    GRASPKIT_TRY(o.truncated, Flag(value, where, "truncated"));
    GRASPKIT_TRY(o.occluded, Flag(value, where, "occluded"));
    GRASPKIT_TRY(o.iscrowd, Flag(value, where, "iscrowd"));
    GRASPKIT_TRY(o.group_id, OptionalInt(value, where, "group_id"));
    GRASPKIT_TRY(o.track_id, OptionalInt(value, where, "track_id"));
    GRASPKIT_TRY(const json* score, Field(value, where, "score", false));
    if (score) {
      GRASPKIT_TRY(o.score, Number(*score, JsonKey(where, "score")));
    }
    GRASPKIT_TRY(const json* attributes, Field(value, where, "attributes", false));
    if (attributes) {
      GRASPKIT_TRY(o.attributes, AttributesAt(*attributes, JsonKey(where, "attributes")));
    }
    return o;
  }

 private:
  std::string tar_, member_;
};

}  // namespace

ordered_json AttributesJson(const Attributes& attributes) {
  ordered_json out = ordered_json::object();
  for (const auto& [key, value] : attributes) out[key] = Ordered(value);
  return out;
}

ordered_json SampleJson(const Sample& s, const Dataset& header, const std::string& key,
                        const std::string& image_member) {
  ordered_json out;
  out["schema"] = kSampleSchema;
  out["key"] = key;
  out["image_path"] = s.image_path;
  out["image"] = image_member.empty() ? ordered_json(nullptr) : ordered_json(image_member);
  out["width"] = s.width;
  out["height"] = s.height;
  out["channels"] = s.channels;
  out["split"] = s.split;
  if (s.source_id) out["source_id"] = *s.source_id;
  if (!s.attributes.empty()) out["attributes"] = AttributesJson(s.attributes);
  ordered_json objects = ordered_json::array();
  for (const Object& o : s.objects) objects.push_back(ObjectJson(o, header));
  out["objects"] = std::move(objects);
  return out;
}

Result<ParsedSample> ParseSampleJson(const std::string& bytes, const std::string& tar, const std::string& member,
                                     const std::string& key) {
  const SampleReader r(tar, member);
  Result<json> parsed = ParseJson(bytes, tar);
  if (!parsed) {
    Error e = parsed.error();
    e.where = "member " + member + (e.where.empty() ? "" : ", " + e.where);
    return Fail(std::move(e));
  }
  const json& doc = *parsed;
  const std::string top = "$";
  GRASPKIT_RETURN_IF_ERROR(r.Type(doc, json::value_t::object, top));
  GRASPKIT_TRY(const std::string schema, r.String(doc, top, "schema", true));
  if (schema != kSampleSchema)
    return r.Fails("$.schema", "schema '" + Printable(schema) + "' is not " + kSampleSchema);
  GRASPKIT_TRY(const std::string stored_key, r.String(doc, top, "key", true));
  if (stored_key != key) return r.Fails("$.key", "the key '" + Printable(stored_key) + "' is not the member's ('" + Printable(key) + "')");
  ParsedSample out;
  Sample& s = out.sample;
  GRASPKIT_TRY(s.image_path, r.String(doc, top, "image_path", true));
  GRASPKIT_TRY(out.image_member, r.String(doc, top, "image", false));
  for (const char* field : {"width", "height", "channels"}) {
    GRASPKIT_TRY(const std::optional<int> n, r.OptionalInt(doc, top, field));
    if (n && *n < 0) return r.Fails(JsonKey(top, field), fmt::format("{} must be >= 0", *n));
    (field[0] == 'w' ? s.width : field[0] == 'h' ? s.height : s.channels) = n.value_or(0);
  }
  GRASPKIT_TRY(s.split, r.String(doc, top, "split", false));
  GRASPKIT_TRY(const json* source_id, r.Field(doc, top, "source_id", false));
  if (source_id) {
    GRASPKIT_TRY(s.source_id, r.Integer(*source_id, "$.source_id"));
  }
  GRASPKIT_TRY(const json* attributes, r.Field(doc, top, "attributes", false));
  if (attributes) {
    GRASPKIT_TRY(s.attributes, r.AttributesAt(*attributes, "$.attributes"));
  }
  GRASPKIT_TRY(const json* objects, r.Field(doc, top, "objects", true));
  GRASPKIT_RETURN_IF_ERROR(r.Type(*objects, json::value_t::array, "$.objects"));
  for (size_t i = 0; i < objects->size(); ++i) {
    std::string category;
    GRASPKIT_TRY(Object o, r.ObjectAt((*objects)[i], fmt::format("$.objects[{}]", i), category));
    s.objects.push_back(std::move(o));
    out.categories.push_back(std::move(category));
  }
  return out;
}

}  // namespace graspkit::formats
