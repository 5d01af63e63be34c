// SPDX-License-Identifier: MIT
// The text of Cornell, Jacquard and box-list files (formats/grasp_lists.h).
#include "formats/grasp_lists.h"

#include <cmath>

#include <fmt/format.h>

#include "core/angle_conventions.h"
#include "formats/text_lines.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

Result<std::vector<Grasp>> ParseCornellRectangles(std::string_view text, const std::string& file, int& nan_blocks) {
  std::vector<Grasp> grasps;
  std::array<Point, 4> corners;
  int in_block = 0, last_line = 0;
  bool block_has_nan = false;
  std::vector<std::string_view> tokens;
  GRASPKIT_RETURN_IF_ERROR(ForEachLine(text, [&](std::string_view line, int number) -> Status {
    last_line = number;
    const std::string where = LinePlace(number);
    SplitTokens(line, tokens);
    if (tokens.size() != 2) return Fail(fmt::format("expected a corner \"x y\", got {} fields", tokens.size()), file, where);
    double xy[2];
    for (int i = 0; i < 2; ++i) {
      const std::optional<double> v = ParseDouble(tokens[i]);
      if (!v) return Fail("expected a number, got '" + std::string(tokens[i]) + "'", file, where);
      if (std::isnan(*v)) block_has_nan = true;
      else if (!std::isfinite(*v)) return Fail("not a finite number: '" + std::string(tokens[i]) + "'", file, where);
      xy[i] = *v;
    }
    corners[in_block] = Point(xy[0], xy[1]);
    if (++in_block < 4) return {};
    // A NaN anywhere drops the whole rectangle, so the following blocks stay in step.
    if (block_has_nan) ++nan_blocks;
    else grasps.push_back(GraspFromCornell(corners));
    in_block = 0;
    block_has_nan = false;
    return {};
  }));
  if (in_block != 0)
    return Fail(fmt::format("the file ends inside a rectangle ({} of its 4 corner lines)", in_block), file,
                LinePlace(last_line));
  return grasps;
}

std::string FormatCornellRectangles(const std::vector<Grasp>& grasps) {
  std::string out;
  for (const Grasp& grasp : grasps)
    for (const Point& p : CornellCorners(grasp)) out += FormatNumber(p.x) + " " + FormatNumber(p.y) + "\n";
  return out;
}

Result<std::vector<Grasp>> ParseJacquardGrasps(std::string_view text, const std::string& file) {
  std::vector<Grasp> grasps;
  std::vector<std::string_view> tokens;
  GRASPKIT_RETURN_IF_ERROR(ForEachLine(text, [&](std::string_view line, int number) -> Status {
    const std::string where = LinePlace(number);
    SplitTokens(line, tokens, ';');
    if (tokens.size() != 5)
      return Fail(fmt::format("expected x;y;theta;opening;jaw, got {} field{}", tokens.size(),
                              tokens.size() == 1 ? "" : "s"),
                  file, where);
    double v[5];
    for (int i = 0; i < 5; ++i) {
      GRASPKIT_TRY(v[i], ParseFinite(tokens[i], file, where));
    }
    if (!(v[3] > 0 && v[4] > 0))
      return Fail(fmt::format("opening and jaw must be positive, got {} and {}", FormatNumber(v[3]), FormatNumber(v[4])),
                  file, where);
    grasps.push_back(GraspFromJacquard(v[0], v[1], v[2], v[3], v[4]));
    return {};
  }));
  return grasps;
}

std::string FormatJacquardGrasps(const std::vector<Grasp>& grasps) {
  std::string out;
  for (const Grasp& grasp : grasps) {
    const std::array<double, 5> v = ToJacquard(grasp);
    out += FormatNumber(v[0]) + ";" + FormatNumber(v[1]) + ";" + FormatNumber(v[2]) + ";" + FormatNumber(v[3]) + ";" +
           FormatNumber(v[4]) + "\n";
  }
  return out;
}

Result<std::vector<BoxListEntry>> ParseBoxList(std::string_view text, const std::string& file) {
  std::vector<BoxListEntry> entries;
  std::vector<std::string_view> tokens;
  GRASPKIT_RETURN_IF_ERROR(ForEachLine(text, [&](std::string_view line, int number) -> Status {
    const std::string where = LinePlace(number);
    SplitTokens(line, tokens);
    if ((tokens.size() - 1) % 5 != 0)
      return Fail(fmt::format("expected the image, then groups of class x1 y1 x2 y2; got {} fields after the image",
                              tokens.size() - 1),
                  file, where);
    BoxListEntry entry;
    entry.image = std::string(tokens[0]);
    entry.line = number;
    for (size_t i = 1; i < tokens.size(); i += 5) {
      double v[4];
      for (int k = 0; k < 4; ++k) {
        GRASPKIT_TRY(v[k], ParseFinite(tokens[i + 1 + k], file, where));
      }
      if (!(v[2] > v[0] && v[3] > v[1]))
        return Fail(fmt::format("box of '{}' has zero or negative size ({} {} {} {})", std::string(tokens[i]),
                                std::string(tokens[i + 1]), std::string(tokens[i + 2]), std::string(tokens[i + 3]),
                                std::string(tokens[i + 4])),
                    file, where);
      entry.boxes.emplace_back(std::string(tokens[i]), Box{v[0], v[1], v[2], v[3]});
    }
    entries.push_back(std::move(entry));
    return {};
  }));
  return entries;
}

std::string FormatBoxListLine(const Sample& sample, const std::string& image, const Dataset& dataset,
                              Report& report) {
  std::string out = image;
  for (const Object& object : sample.objects) {
    const Box& box = std::get<Box>(object.geometry);
    std::string name = dataset.CategoryName(object.category_id);
    if (name.find_first_of(" \t") != std::string::npos) {
      for (char& c : name)
        if (c == ' ' || c == '\t') c = '_';
      report.Count("class names with blanks written with '_' (box-list fields are blank-separated)");
    }
    out += " " + name + " " + FormatNumber(box.x0) + " " + FormatNumber(box.y0) + " " + FormatNumber(box.x1) + " " +
           FormatNumber(box.y1);
  }
  return out + "\n";
}

}  // namespace graspkit::formats
