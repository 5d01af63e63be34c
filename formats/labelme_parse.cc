// SPDX-License-Identifier: MIT
// Reading one LabelMe file (formats/labelme.h): shapes, group_id merging, image checks.
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/angle_conventions.h"
#include "core/files.h"
#include "core/geometry_ops.h"
#include "core/image_codecs.h"
#include "core/rle.h"
#include "formats/base64.h"
#include "formats/derive.h"
#include "formats/image_size.h"
#include "formats/json_support.h"
#include "formats/labelme.h"
#include "formats/labelme_keys.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;

using labelme::IsOneOf;
using labelme::kFlagFields;

struct Shape {
  std::string label;
  std::string type;
  std::optional<int> group_id;
  Object object;  // geometry, flags, attributes (flags, description, unknown keys)
  std::string where;
};

bool IsAreaType(const std::string& type) {
  return type == "polygon" || type == "rectangle" || type == "oriented_rectangle" || type == "circle" ||
         type == "mask";
}

class FileParser {
 public:
  FileParser(const std::string& path, const fs::path& image_dir) : path_(path), image_dir_(image_dir) {}

  Result<ParsedLabelMe> Parse(const std::string& bytes, bool lenient, Report& report) {
    GRASPKIT_TRY(const json root, ParseJson(bytes, path_));
    GRASPKIT_RETURN_IF_ERROR(ExpectType(root, json::value_t::object, path_, "$"));
    ParsedLabelMe parsed;
    Sample& sample = parsed.sample;
    GRASPKIT_RETURN_IF_ERROR(ParseImage(root, sample, lenient, report));
    GRASPKIT_RETURN_IF_ERROR(ParseTopLevel(root, sample));

    const json* shapes = Find(root, "shapes");
    if (!shapes) return Fail("missing \"shapes\" (not a LabelMe file)", path_, "$");
    GRASPKIT_RETURN_IF_ERROR(ExpectType(*shapes, json::value_t::array, path_, "$.shapes"));
    std::vector<Shape> parsed_shapes;
    for (size_t i = 0; i < shapes->size(); ++i) {
      Result<Shape> shape = ParseShape((*shapes)[i], "$.shapes[" + std::to_string(i) + "]", sample);
      if (shape) {
        parsed_shapes.push_back(std::move(*shape));
      } else if (lenient) {
        parsed.skipped.push_back(shape.error());
      } else {
        return tl::unexpected(shape.error());
      }
    }
    GRASPKIT_RETURN_IF_ERROR(MergeGroups(std::move(parsed_shapes), parsed, report));
    return parsed;
  }

 private:
  static const json* Find(const json& object, const char* key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  Status ParseImage(const json& root, Sample& sample, bool lenient, Report& report) {
    const json* image_path = Find(root, "imagePath");
    if (image_path && !image_path->is_null()) {
      GRASPKIT_RETURN_IF_ERROR(ExpectType(*image_path, json::value_t::string, path_, "$.imagePath"));
      std::string text = image_path->get<std::string>();
      std::replace(text.begin(), text.end(), '\\', '/');  // written on Windows
      sample.image_path = fs::path(text).lexically_normal().generic_string();
    }
    if (const json* data = Find(root, "imageData"); data && !data->is_null()) {
      GRASPKIT_RETURN_IF_ERROR(ExpectType(*data, json::value_t::string, path_, "$.imageData"));
      std::optional<std::string> bytes = DecodeBase64(data->get_ref<const std::string&>());
      if (!bytes) return Fail("imageData is not base64", path_, "$.imageData");
      sample.embedded_image = std::move(*bytes);
    }
    if (sample.image_path.empty() && !sample.embedded_image.empty())
      sample.image_path = fs::path(path_).stem().string() + SniffImageExtension(sample.embedded_image);
    for (auto [key, field] : {std::pair{"imageHeight", &Sample::height}, std::pair{"imageWidth", &Sample::width}}) {
      const json* value = Find(root, key);
      if (!value || value->is_null()) continue;
      GRASPKIT_TRY(const int64_t n, ExpectInteger(*value, path_, std::string("$.") + key));
      if (n < 0 || n > 1000000)
        return Fail("expected a size between 0 and 1000000, got " + std::to_string(n), path_, std::string("$.") + key);
      sample.*field = static_cast<int>(n);
    }
    // The image's own size, from the embedded bytes or the file beside the labels.
    std::optional<ImageSize> actual;
    const fs::path file = image_dir_ / sample.image_path;
    std::error_code ec;
    if (!sample.embedded_image.empty()) {
      GRASPKIT_TRY(actual, ImageSizeOf(sample.embedded_image, path_ + ": $.imageData"));
    } else if (!sample.image_path.empty() && fs::is_regular_file(file, ec)) {
      GRASPKIT_TRY(actual, ReadImageSize(file));
    }
    if (!actual) return {};
    sample.channels = actual->channels;
    const std::string source =
        sample.embedded_image.empty() ? "the image file " + file.filename().string() : "imageData";
    for (auto [key, field, real] : {std::tuple{"imageHeight", &Sample::height, actual->height},
                                    std::tuple{"imageWidth", &Sample::width, actual->width}}) {
      if (sample.*field == real) continue;
      if (sample.*field != 0 && !lenient)
        return Fail(fmt::format("{} {} does not match {} ({}x{} pixels)", key, sample.*field, source,
                                actual->width, actual->height),
                    path_, std::string("$.") + key);
      if (sample.*field != 0) {
        report.Count("LabelMe image sizes that disagree with the image (the label's kept)");
        continue;
      }
      sample.*field = real;
    }
    return {};
  }

  Status ParseTopLevel(const json& root, Sample& sample) {
    for (const auto& [key, value] : root.items()) {
      if (key == "version") {
        sample.attributes["labelme:version"] = value;
      } else if (key == "flags") {
        if (value.is_null()) continue;
        GRASPKIT_RETURN_IF_ERROR(ExpectFlags(value, [] { return std::string("$.flags"); }));
        if (!value.empty()) sample.attributes["flags"] = value;
      } else if (key == "split") {
        GRASPKIT_RETURN_IF_ERROR(ExpectType(value, json::value_t::string, path_, "$.split"));
        sample.split = value.get<std::string>();
        if (const std::string why = UnsafeFileNameReason(sample.split); !why.empty())
          return Fail("split '" + Printable(sample.split) + "' cannot be a folder name: " + why, path_, "$.split");
      } else if (!IsOneOf(key, labelme::kTopKeys)) {
        sample.attributes[key] = value;
      }
    }
    return {};
  }

  template <typename Where>
  Status ExpectFlags(const json& flags, Where&& where) {
    GRASPKIT_RETURN_IF_ERROR(ExpectType(flags, json::value_t::object, path_, where));
    for (const auto& item : flags.items())  // not a structured binding: clang before 16 cannot capture one in a lambda
      GRASPKIT_RETURN_IF_ERROR(
          ExpectType(item.value(), json::value_t::boolean, path_, [&] { return JsonKey(where(), item.key()); }));
    return {};
  }

  Result<std::vector<Point>> ParsePoints(const json& shape, const std::string& where) {
    const json* points = Find(shape, "points");
    if (!points) return Fail("missing \"points\"", path_, where);
    GRASPKIT_RETURN_IF_ERROR(ExpectType(*points, json::value_t::array, path_, [&] { return where + ".points"; }));
    std::vector<Point> out;
    out.reserve(points->size());
    for (size_t i = 0; i < points->size(); ++i) {
      const json& p = (*points)[i];
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number()) {
        const double x = p[0].get<double>(), y = p[1].get<double>();
        if (std::isfinite(x) && std::isfinite(y)) {
          out.emplace_back(x, y);
          continue;
        }
      }
      // Not a good point: say exactly what is wrong, and where.
      const std::string p_where = where + ".points[" + std::to_string(i) + "]";
      if (!p.is_array() || p.size() != 2)
        return Fail("expected a point [x, y], got " + Describe(p), path_, p_where);
      GRASPKIT_TRY(const double x, ExpectFinite(p[0], path_, p_where + "[0]"));
      GRASPKIT_TRY(const double y, ExpectFinite(p[1], path_, p_where + "[1]"));
      out.emplace_back(x, y);
    }
    return out;
  }

  Status ExpectCount(const std::string& type, const std::vector<Point>& points, size_t min, size_t max,
                     const std::string& where) {
    if (points.size() >= min && points.size() <= max) return {};
    const std::string need = min == max                  ? fmt::format("exactly {}", min)
                             : max == static_cast<size_t>(-1) ? fmt::format("at least {}", min)
                                                             : fmt::format("{} to {}", min, max);
    return Fail(fmt::format("{} needs {} point{}, got {}", type, need, min == 1 && max == 1 ? "" : "s", points.size()),
                path_, where + ".points");
  }

  Result<Mask> ParseMask(const json& shape, const std::vector<Point>& points, const Sample& sample,
                         const std::string& where) {
    const json* mask = Find(shape, "mask");
    if (!mask || mask->is_null()) return Fail("mask shape without \"mask\"", path_, where);
    GRASPKIT_RETURN_IF_ERROR(ExpectType(*mask, json::value_t::string, path_, where + ".mask"));
    if (sample.width <= 0 || sample.height <= 0)
      return Fail("mask shape needs imageHeight and imageWidth", path_, where);
    const std::optional<std::string> png = DecodeBase64(mask->get_ref<const std::string&>());
    if (!png) return Fail("mask is not base64", path_, where + ".mask");
    const cv::Mat buffer(1, static_cast<int>(png->size()), CV_8U, const_cast<char*>(png->data()));
    const cv::Mat decoded = DecodeImage(buffer, cv::IMREAD_UNCHANGED);
    if (decoded.empty()) return Fail("mask is not a PNG image", path_, where + ".mask");
    std::vector<cv::Mat> channels;
    cv::split(decoded, channels);
    cv::Mat patch = channels[0] != 0;
    for (size_t c = 1; c < channels.size(); ++c) patch |= channels[c] != 0;
    // As labelme pastes it: the patch's top-left at the rounded first point.
    const int x0 = static_cast<int>(std::lround(points[0].x)), y0 = static_cast<int>(std::lround(points[0].y));
    cv::Mat full = cv::Mat::zeros(sample.height, sample.width, CV_8U);
    const cv::Rect into = cv::Rect(x0, y0, patch.cols, patch.rows) & cv::Rect(0, 0, sample.width, sample.height);
    if (into.area() > 0) patch(into - cv::Point(x0, y0)).copyTo(full(into));
    return rle::Encode(full);
  }

  Result<Shape> ParseShape(const json& j, const std::string& where, const Sample& sample) {
    GRASPKIT_RETURN_IF_ERROR(ExpectType(j, json::value_t::object, path_, [&] { return where; }));
    Shape shape;
    shape.where = where;
    const json* label = Find(j, "label");
    if (!label) return Fail("missing \"label\"", path_, where);
    GRASPKIT_RETURN_IF_ERROR(ExpectType(*label, json::value_t::string, path_, [&] { return where + ".label"; }));
    shape.label = label->get<std::string>();
    if (shape.label.empty()) return Fail("empty label", path_, where + ".label");
    shape.type = "polygon";  // labelme 3 files have no shape_type
    if (const json* type = Find(j, "shape_type"); type && !type->is_null()) {
      GRASPKIT_RETURN_IF_ERROR(
          ExpectType(*type, json::value_t::string, path_, [&] { return where + ".shape_type"; }));
      shape.type = type->get<std::string>();
    }
    if (const json* gid = Find(j, "group_id"); gid && !gid->is_null()) {
      GRASPKIT_TRY(const int64_t id, ExpectInteger(*gid, path_, [&] { return where + ".group_id"; }));
      shape.group_id = static_cast<int>(id);
    }
    GRASPKIT_TRY(std::vector<Point> points, ParsePoints(j, where));
    GRASPKIT_RETURN_IF_ERROR(ParseGeometry(j, shape, std::move(points), sample));
    return ParseShapeFields(j, std::move(shape));
  }

  Status ParseGeometry(const json& j, Shape& shape, std::vector<Point> points, const Sample& sample) {
    const std::string& type = shape.type;
    const std::string& where = shape.where;
    Object& o = shape.object;
    constexpr size_t kAny = static_cast<size_t>(-1);
    if (type == "polygon") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 3, kAny, where));
      o.geometry = Polygon{{std::move(points)}};
    } else if (type == "rectangle") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 2, 2, where));
      const Box box = BoundingBox(points);
      if (!(box.Width() > 0) || !(box.Height() > 0))
        return Fail(fmt::format("rectangle has no area ({} x {} pixels)", box.Width(), box.Height()), path_,
                    where + ".points");
      o.geometry = box;
    } else if (type == "oriented_rectangle") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 4, 4, where));
      const std::array<Point, 4> c = {points[0], points[1], points[2], points[3]};
      const RotatedBox box = FromCornersKeepingStart(c);
      if (!(box.w > 0) || !(box.h > 0)) return Fail("oriented_rectangle has no area", path_, where + ".points");
      const double tolerance = 1e-6 * (1 + box.w + box.h);
      const Point d1 = c[2] - c[0], d2 = c[3] - c[1];
      const bool rectangle = std::abs(cv::norm(d1) - cv::norm(d2)) < tolerance &&
                             cv::norm((c[0] + c[2]) - (c[1] + c[3])) < tolerance;
      if (rectangle) {
        o.geometry = Canonical(box);
      } else {
        o.geometry = Polygon{{std::move(points)}};
        o.attributes["labelme:shape_type"] = type;
      }
    } else if (type == "circle") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 2, 2, where));
      const double radius = cv::norm(points[1] - points[0]);
      if (!(radius > 0)) return Fail("circle has no area (its two points coincide)", path_, where + ".points");
      o.geometry = Circle{points[0], radius};
    } else if (type == "line" || type == "linestrip") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 2, type == "line" ? 2 : kAny, where));
      if (type == "linestrip" && points.size() == 2) o.attributes["labelme:shape_type"] = type;
      o.geometry = Polyline{std::move(points)};
    } else if (type == "point" || type == "points") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 1, type == "point" ? 1 : kAny, where));
      if (type == "points" && points.size() == 1) o.attributes["labelme:shape_type"] = type;
      o.geometry = PointSet{std::move(points), {}};
    } else if (type == "mask") {
      GRASPKIT_RETURN_IF_ERROR(ExpectCount(type, points, 2, 2, where));
      GRASPKIT_TRY(o.geometry, ParseMask(j, points, sample, where));
    } else {
      return Fail("unknown shape_type '" + type +
                      "' (expected polygon, rectangle, oriented_rectangle, circle, line, linestrip, point, points "
                      "or mask)",
                  path_, where + ".shape_type");
    }
    return {};
  }

  Result<Shape> ParseShapeFields(const json& j, Shape shape) {
    Object& o = shape.object;
    const std::string& where = shape.where;
    for (const auto& [key, value] : j.items()) {
      if (key == "flags") {
        if (value.is_null()) continue;
        GRASPKIT_RETURN_IF_ERROR(ExpectFlags(value, [&] { return where + ".flags"; }));
        if (value.empty()) continue;
        json rest = json::object();
        for (const auto& [name, flag] : value.items()) {
          bool model = false;
          for (const labelme::FlagField& f : kFlagFields)
            if (name == f.name) o.*f.field = flag.get<bool>(), model = true;
          if (!model) rest[name] = flag;
        }
        if (!rest.empty()) o.attributes["flags"] = std::move(rest);
      } else if (key == "description") {
        if (value.is_null()) continue;
        GRASPKIT_RETURN_IF_ERROR(
            ExpectType(value, json::value_t::string, path_, [&] { return where + ".description"; }));
        if (!value.get_ref<const std::string&>().empty()) o.attributes["description"] = value;
      } else if (key == "score" && value.is_number()) {
        GRASPKIT_TRY(o.score, ExpectFinite(value, path_, where + ".score"));
      } else if (key == "track_id" && value.is_number_integer()) {
        o.track_id = value.get<int>();
      } else if (!IsOneOf(key, labelme::kShapeKeys)) {
        o.attributes[key] = value;
      }
    }
    return shape;
  }

  // One object per shape, except area shapes sharing (label, group_id): one per group.
  Status MergeGroups(std::vector<Shape> shapes, ParsedLabelMe& out, Report& report) {
    const Sample& sample = out.sample;
    std::map<std::pair<std::string, int>, size_t> group_of;  // -> index into `groups`
    std::vector<std::vector<Shape>> groups;
    for (Shape& shape : shapes) {
      if (shape.group_id && IsAreaType(shape.type)) {
        auto [it, fresh] = group_of.emplace(std::pair{shape.label, *shape.group_id}, groups.size());
        if (!fresh) {
          groups[it->second].push_back(std::move(shape));
          continue;
        }
      }
      groups.emplace_back();
      groups.back().push_back(std::move(shape));
    }
    for (std::vector<Shape>& group : groups) {
      Object object = std::move(group.front().object);
      object.group_id = group.front().group_id;
      if (group.size() > 1) GRASPKIT_RETURN_IF_ERROR(MergeInto(object, group, sample, report));
      out.sample.objects.push_back(std::move(object));
      out.class_names.push_back(group.front().label);
      out.wheres.push_back(group.front().where);
    }
    return {};
  }

  // Turns `object` (the group's first shape) into the union of all the group's shapes.
  Status MergeInto(Object& object, const std::vector<Shape>& group, const Sample& sample, Report& report) {
    json parts = json::array();
    bool any_mask = false;
    for (const Shape& s : group) any_mask = any_mask || s.type == "mask";
    Polygon rings;
    std::vector<Mask> masks;
    for (size_t k = 0; k < group.size(); ++k) {
      const Shape& s = group[k];
      const Geometry& g = k == 0 ? object.geometry : s.object.geometry;
      json part = {{"shape_type", s.type}};
      Attributes extras = k == 0 ? object.attributes : s.object.attributes;
      extras.erase("labelme:shape_type");
      if (!extras.empty()) part["attributes"] = extras;
      parts.push_back(std::move(part));
      if (const Mask* m = std::get_if<Mask>(&g)) {
        masks.push_back(*m);
        continue;
      }
      Polygon ring;
      if (const Box* b = std::get_if<Box>(&g)) ring = PolygonOf(*b);
      if (const RotatedBox* r = std::get_if<RotatedBox>(&g)) ring = PolygonOf(*r);
      if (const Polygon* p = std::get_if<Polygon>(&g)) ring = *p;
      if (const Circle* c = std::get_if<Circle>(&g)) {
        ring = PolygonOf(*c, kCirclePolygonVertices);
        report.Count("circles in LabelMe groups approximated by " + std::to_string(kCirclePolygonVertices) +
                     "-gon polygons");
      }
      if (any_mask) {
        masks.push_back(rle::FromPolygon(ring, sample.height, sample.width));
        report.Count("LabelMe shapes rasterised to merge with masks in their group");
      } else {
        rings.rings.push_back(std::move(ring.rings.front()));
      }
    }
    if (any_mask) {
      object.geometry = rle::Merge(masks, rle::MergeOp::kUnion);
    } else {
      object.geometry = std::move(rings);
    }
    object.attributes.erase("labelme:shape_type");
    object.attributes["labelme:parts"] = std::move(parts);
    report.Count("LabelMe shapes merged into instances by group_id", static_cast<int64_t>(group.size()));
    return {};
  }

  std::string path_;
  fs::path image_dir_;
};

}  // namespace

Result<ParsedLabelMe> ParseLabelMe(const std::string& bytes, const std::string& path, const fs::path& image_dir,
                                   bool lenient, Report& report) {
  return FileParser(path, image_dir).Parse(bytes, lenient, report);
}

}  // namespace graspkit::formats
