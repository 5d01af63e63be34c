// SPDX-License-Identifier: MIT
#include "motion/track_table.h"

#include <algorithm>
#include <iterator>
#include <unordered_set>

#include <fmt/format.h>

#include "core/files.h"
#include "formats/text_numbers.h"

namespace graspkit::motion {

void TrackSequence::Index() {
  const auto by_frame = [](const TrackBox& a, const TrackBox& b) { return a.frame < b.frame; };
  if (!std::is_sorted(rows.begin(), rows.end(), by_frame)) std::stable_sort(rows.begin(), rows.end(), by_frame);
  if (!rows.empty()) frames = std::max(frames, rows.back().frame);
  starts_.assign(frames + 1, rows.size());
  size_t r = 0;
  for (int f = 1; f <= frames; ++f) {
    starts_[f - 1] = r;
    while (r < rows.size() && rows[r].frame == f) ++r;
  }
  starts_[frames] = rows.size();
}

namespace {

// Splits a row at commas or blanks (MOT files use commas; some tools write spaces).
void SplitRow(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ',' && line[j] != ' ' && line[j] != '\t') ++j;
    cells.push_back(line.substr(i, j - i));
    while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
    i = j < line.size() && line[j] == ',' ? j + 1 : j;
  }
}

Status CheckUniqueIds(const TrackSequence& sequence, const std::string& path, const std::vector<int>& lines) {
  std::unordered_set<int64_t> seen;
  for (size_t r = 0; r < sequence.rows.size(); ++r) {
    const TrackBox& row = sequence.rows[r];
    if (row.id < 0) continue;
    if (!seen.insert(static_cast<int64_t>(row.frame) << 32 | static_cast<uint32_t>(row.id)).second)
      return Fail(fmt::format("id {} appears twice in frame {}", row.id, row.frame), path, "line " + std::to_string(lines[r]));
  }
  return {};
}

}  // namespace

Result<TrackSequence> ParseMot(std::string_view text, const std::string& path, MotRole role) {
  TrackSequence sequence;
  sequence.name = std::filesystem::path(path).stem().string();
  std::vector<std::string_view> cells;
  std::vector<int> lines;  // each row's line, for messages
  const size_t expected = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  sequence.rows.reserve(expected);
  lines.reserve(expected);
  int number = 0;
  size_t start = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") start = 3;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (formats::Trim(line).empty()) continue;
    SplitRow(line, cells);
    const auto where = [number] { return "line " + std::to_string(number); };  // built only for a message
    if (cells.size() < 6)
      return Fail(fmt::format("expected at least 6 values (frame, id, left, top, width, height), got {}", cells.size()),
                  path, where());
    double v[9] = {0, 0, 0, 0, 0, 0, 1, -1, -1};
    const size_t used = std::min<size_t>(cells.size(), 9);
    for (size_t c = 0; c < used; ++c) {
      const std::optional<double> value = formats::ParseDouble(cells[c]);
      if (!value || !std::isfinite(*value)) return Fail(formats::ParseFinite(cells[c], path, where()).error());
      v[c] = *value;
    }
    // Frames are indexed densely (and TrackEval's metrics walk every frame): a bound keeps a
    // typo such as 777777770 from asking for gigabytes (found by fuzz/mot_text).
    if (v[0] != std::floor(v[0]) || v[0] < 1 || v[0] > kMaxFrame)
      return Fail(fmt::format("frame must be a whole number from 1 to {}, got {}", kMaxFrame, formats::FormatNumber(v[0])),
                  path, where());
    if (v[1] != std::floor(v[1]) || v[1] < -1 || v[1] > 2e9)
      return Fail(fmt::format("id must be a whole number (-1 for none), got {}", formats::FormatNumber(v[1])), path, where());
    if (v[4] < 0 || v[5] < 0)
      return Fail(fmt::format("negative box size {} x {}", formats::FormatNumber(v[4]), formats::FormatNumber(v[5])), path,
                  where());
    TrackBox row;
    row.frame = static_cast<int>(v[0]);
    row.id = static_cast<int>(v[1]);
    row.box = {v[2], v[3], v[2] + v[4], v[3] + v[5]};
    row.score = v[6];
    if (role == MotRole::kTruth) {
      if (row.id < 0) return Fail("a truth row needs an id, got -1", path, where());
      if (v[7] != std::floor(v[7]) || v[7] < -1 || v[7] > 2e9)
        return Fail(fmt::format("class must be a whole number (-1 for none), got {}", formats::FormatNumber(v[7])), path,
                    where());
      row.category = static_cast<int>(v[7]);
      row.visibility = v[8];
    }
    sequence.rows.push_back(row);
    lines.push_back(number);
  }
  // Unique ids per frame, checked in file order before sorting so the line named is the
  // second occurrence.
  if (auto ok = CheckUniqueIds(sequence, path, lines); !ok) return Fail(ok.error());
  sequence.Index();
  return sequence;
}

Result<TrackSequence> ReadMot(const std::filesystem::path& path, MotRole role) {
  auto text = ReadFile(path);
  if (!text) return Fail(text.error());
  return ParseMot(*text, path.string(), role);
}

std::string FormatMot(const TrackSequence& sequence) {
  std::string out;
  out.reserve(sequence.rows.size() * 48);
  for (const TrackBox& row : sequence.rows) {
    out += std::to_string(row.frame);
    out += ',';
    out += std::to_string(row.id);
    // Ten significant digits: the width read as left + width comes back without the
    // subtraction's last-bit noise (25.932, not 25.932000000000002), 1e-6 px at 10,000 px.
    fmt::format_to(std::back_inserter(out), ",{:.10g},{:.10g},{:.10g},{:.10g}", row.box.x0, row.box.y0, row.box.Width(),
                   row.box.Height());
    formats::AppendNumber(out, row.score, ',');
    out += ",-1,-1,-1\n";
  }
  return out;
}

}  // namespace graspkit::motion
