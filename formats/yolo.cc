// SPDX-License-Identifier: MIT
// YOLO label lines: one file's text to objects and back (formats/yolo.h).
#include "formats/yolo.h"

#include <algorithm>

#include <fmt/format.h>

#include "formats/text_lines.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

namespace {

// A normalised value in [0, 1]; `what` names it in the error ("x of corner 2").
Result<double> Normalised(std::string_view token, const std::string& what, const std::string& file,
                          const std::string& where) {
  GRASPKIT_TRY(const double value, ParseFinite(token, file, where));
  if (value < 0 || value > 1)
    return Fail(fmt::format("YOLO coordinates are normalised to [0, 1], got {} ({})", std::string(Trim(token)), what),
                file, where);
  return value;
}

const char* ExpectedValues(Format format) {
  return format == Format::kYoloObb
             ? "a class and 4 corners (9 values, 10 with a confidence)"
             : "a class and a box (5 values, 6 with a confidence) or a polygon of 3 or more points";
}

Result<ParsedYoloObject> ParseLine(const std::vector<std::string_view>& tokens, const std::string& file, int number,
                                   Format format, int width, int height, int class_count) {
  const std::string where = LinePlace(number);
  const size_t n = tokens.size();
  const bool obb = format == Format::kYoloObb;
  const bool box = !obb && (n == 5 || n == 6);
  const bool polygon = obb ? (n == 9 || n == 10) : n >= 7;
  if (!box && !polygon) return Fail(fmt::format("expected {}, got {} values", ExpectedValues(format), n), file, where);
  GRASPKIT_TRY(const int64_t index, ParseInteger(tokens[0], file, where));
  if (index < 0) return Fail(fmt::format("class index {} is negative", index), file, where);
  if (class_count > 0 && index >= class_count)
    return Fail(fmt::format("class index {} is not among the {} names (0..{})", index, class_count, class_count - 1),
                file, where);
  ParsedYoloObject parsed;
  parsed.line = number;
  parsed.object.category_id = static_cast<int>(index) + 1;
  // A trailing confidence makes the count of coordinates odd (box: 5 -> 6).
  const bool scored = box ? n == 6 : (obb ? n == 10 : n % 2 == 0);
  const size_t coordinates = n - 1 - (scored ? 1 : 0);
  if (scored) {
    GRASPKIT_TRY(parsed.object.score, ParseFinite(tokens[n - 1], file, where));
  }
  if (box) {
    double v[4];
    const char* names[4] = {"centre x", "centre y", "width", "height"};
    for (int i = 0; i < 4; ++i) {
      GRASPKIT_TRY(v[i], Normalised(tokens[1 + i], names[i], file, where));
    }
    if (v[2] <= 0 || v[3] <= 0)
      return Fail(fmt::format("box has zero size (width {}, height {})", std::string(tokens[3]),
                              std::string(tokens[4])),
                  file, where);
    const double cx = v[0] * width, cy = v[1] * height, w = v[2] * width, h = v[3] * height;
    parsed.object.geometry = Box{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
    return parsed;
  }
  std::vector<Point> ring(coordinates / 2);
  for (size_t i = 0; i < ring.size(); ++i) {
    GRASPKIT_TRY(const double x, Normalised(tokens[1 + 2 * i], fmt::format("x of point {}", i + 1), file, where));
    GRASPKIT_TRY(const double y, Normalised(tokens[2 + 2 * i], fmt::format("y of point {}", i + 1), file, where));
    ring[i] = Point(x * width, y * height);
  }
  parsed.object.geometry = Polygon{{std::move(ring)}};
  return parsed;
}

}  // namespace

Result<ParsedYoloLabel> ParseYoloLabel(std::string_view text, const std::string& file, Format format, int width,
                                       int height, int class_count, bool lenient) {
  ParsedYoloLabel label;
  std::vector<std::string_view> tokens;
  GRASPKIT_RETURN_IF_ERROR(ForEachLine(text, [&](std::string_view line, int number) -> Status {
    SplitTokens(line, tokens);
    Result<ParsedYoloObject> object = ParseLine(tokens, file, number, format, width, height, class_count);
    if (!object) {
      if (!lenient) return tl::unexpected(object.error());
      label.skipped.push_back(object.error());
      return {};
    }
    label.objects.push_back(std::move(*object));
    return {};
  }));
  return label;
}

std::string FormatYoloLabel(const Sample& sample, const std::map<int, int>& class_index, Format format,
                            Report& report) {
  const double w = sample.width, h = sample.height;
  bool clipped = false;
  auto clip = [&clipped](double v, double hi) {
    const double c = std::clamp(v, 0.0, hi);
    clipped = clipped || c != v;
    return c;
  };
  std::string out;
  for (const Object& object : sample.objects) {
    clipped = false;
    std::string line = std::to_string(class_index.at(object.category_id));
    if (const auto* b = std::get_if<Box>(&object.geometry)) {
      GRASPKIT_CHECK(format != Format::kYoloObb, "YOLO-OBB writer given a box");
      const Box box{clip(b->x0, w), clip(b->y0, h), clip(b->x1, w), clip(b->y1, h)};
      if (box.Width() <= 0 || box.Height() <= 0) {
        report.Count("boxes outside their image or of zero size: dropped (YOLO boxes need a size)");
        continue;
      }
      AppendNumber(line, (box.x0 + box.x1) / 2 / w, ' ');
      AppendNumber(line, (box.y0 + box.y1) / 2 / h, ' ');
      AppendNumber(line, box.Width() / w, ' ');
      AppendNumber(line, box.Height() / h, ' ');
    } else {
      const auto* polygon = std::get_if<Polygon>(&object.geometry);
      GRASPKIT_CHECK(polygon && polygon->rings.size() == 1, "YOLO writer given an unprepared dataset");
      if (polygon->rings[0].size() < 3) {
        report.Count("polygons of fewer than 3 points dropped (YOLO would read them as boxes)");
        continue;
      }
      for (const Point& p : polygon->rings[0]) {
        AppendNumber(line, clip(p.x, w) / w, ' ');
        AppendNumber(line, clip(p.y, h) / h, ' ');
      }
    }
    if (clipped) report.Count("objects clipped to their image (YOLO coordinates lie in [0, 1])");
    if (object.score) AppendNumber(line, *object.score, ' ');
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace graspkit::formats
