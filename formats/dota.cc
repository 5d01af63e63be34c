// SPDX-License-Identifier: MIT
// DOTA label files: one file's text to objects and back (formats/dota.h).
#include "formats/dota.h"

#include <fmt/format.h>

#include "formats/text_lines.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

namespace {

constexpr const char* kDifficultHint = "dota:difficult";

// "imagesource:GoogleEarth" -> ("imagesource", "GoogleEarth"); false for object lines.
bool HeaderLine(std::string_view line, std::string& key, std::string& value) {
  line = Trim(line);
  for (const char* name : {"imagesource", "gsd"}) {
    const std::string_view prefix(name);
    if (line.size() > prefix.size() && line.substr(0, prefix.size()) == prefix && line[prefix.size()] == ':') {
      key = name;
      value = std::string(Trim(line.substr(prefix.size() + 1)));
      return true;
    }
  }
  return false;
}

Result<ParsedDotaObject> ParseObjectLine(const std::vector<std::string_view>& tokens, const std::string& file,
                                         int number) {
  const std::string where = LinePlace(number);
  if (tokens.size() != 9 && tokens.size() != 10)
    return Fail(fmt::format("expected 8 coordinates, a class and a difficulty (0, 1 or 2), got {} field{}",
                            tokens.size(), tokens.size() == 1 ? "" : "s"),
                file, where);
  std::vector<Point> ring(4);
  for (int i = 0; i < 4; ++i) {
    GRASPKIT_TRY(ring[i].x, ParseFinite(tokens[2 * i], file, where));
    GRASPKIT_TRY(ring[i].y, ParseFinite(tokens[2 * i + 1], file, where));
  }
  ParsedDotaObject parsed;
  parsed.line = number;
  parsed.class_name = std::string(tokens[8]);
  parsed.object.geometry = Polygon{{std::move(ring)}};
  if (tokens.size() == 10) {
    const std::optional<int64_t> level = ParseInt(tokens[9]);
    if (!level || *level < 0 || *level > 2)
      return Fail("expected the difficulty 0, 1 or 2 after the class, got '" + std::string(tokens[9]) + "'", file,
                  where);
    parsed.object.difficult = *level > 0;
    if (*level == 2) parsed.object.attributes[kDifficultHint] = 2;
  }
  return parsed;
}

}  // namespace

Result<ParsedDotaLabel> ParseDotaLabel(std::string_view text, const std::string& file, bool lenient) {
  ParsedDotaLabel label;
  std::vector<std::string_view> tokens;
  bool objects_started = false;
  GRASPKIT_RETURN_IF_ERROR(ForEachLine(text, [&](std::string_view line, int number) -> Status {
    std::string key, value;
    if (!objects_started && HeaderLine(line, key, value)) {
      label.attributes[key] = value;
      return {};
    }
    SplitTokens(line, tokens);
    Result<ParsedDotaObject> object = ParseObjectLine(tokens, file, number);
    if (!object) {
      if (!lenient) return tl::unexpected(object.error());
      label.skipped.push_back(object.error());
      return {};
    }
    objects_started = true;
    label.objects.push_back(std::move(*object));
    return {};
  }));
  return label;
}

std::string FormatDotaLabel(const Sample& sample, const Dataset& dataset, Report& report) {
  std::string out;
  for (const char* key : {"imagesource", "gsd"}) {
    const auto it = sample.attributes.find(key);
    if (it == sample.attributes.end()) continue;
    out += std::string(key) + ":" + (it->second.is_string() ? it->second.get<std::string>() : it->second.dump()) + "\n";
  }
  for (const Object& object : sample.objects) {
    const auto* polygon = std::get_if<Polygon>(&object.geometry);
    GRASPKIT_CHECK(polygon && polygon->rings.size() == 1 && polygon->rings[0].size() == 4,
                   "DOTA writer given an unprepared dataset");
    for (const Point& p : polygon->rings[0]) {
      AppendNumber(out, p.x);
      AppendNumber(out, p.y, ' ');
      out += ' ';
    }
    std::string name = dataset.CategoryName(object.category_id);
    if (name.find_first_of(" \t") != std::string::npos) {
      for (char& c : name)
        if (c == ' ' || c == '\t') c = '-';
      report.Count("class names with blanks written with '-' (DOTA fields are blank-separated)");
    }
    int level = object.difficult ? 1 : 0;
    if (const auto it = object.attributes.find(kDifficultHint); object.difficult && it != object.attributes.end() &&
                                                              it->second == 2)
      level = 2;
    out += name + " " + std::to_string(level) + "\n";
  }
  return out;
}

}  // namespace graspkit::formats
