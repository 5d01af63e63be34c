// SPDX-License-Identifier: MIT
#include "formats/voc_detections.h"

#include <map>
#include <unordered_set>

#include <fmt/format.h>

#include "core/files.h"
#include "core/geometry_ops.h"
#include "formats/read_support.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

namespace fs = std::filesystem;

namespace {

bool IsTextFile(const fs::path& p) { return LowerExtension(p) == ".txt"; }

Result<std::vector<fs::path>> DetectionFiles(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    if (!fs::exists(path, ec)) return Fail("no such file or folder", path);
    return std::vector<fs::path>{path};
  }
  GRASPKIT_TRY(std::vector<fs::path> files, ListFiles(path, {".txt"}));
  if (files.empty()) return Fail("no per-class detection files (<class>.txt)", path);
  return files;
}

Status ReadFileLines(const fs::path& file, const Dataset& truth,
                     const std::unordered_map<std::string, int64_t>& by_stem, const ReadOptions& options,
                     DetectionTable& table, Report& report) {
  const Category* category = VocDetectionClass(file, truth);
  if (!category)
    return Fail("the file name names no class of the ground truth (expected <class>.txt or ..._<class>.txt)", file);
  const double shift = options.voc_offset == VocOffset::kOneBased ? 1 : 0;
  return ForEachDetectionLine(
      file, 6, "xmin ymin xmax ymax", by_stem, options, report,
      [&](const std::vector<std::string_view>& tokens, uint32_t image, double score, const std::string& where) -> Status {
        const std::string path = file.string();
        double v[4];
        for (int i = 0; i < 4; ++i) {
          GRASPKIT_TRY(v[i], ParseFinite(tokens[2 + i], path, where));
        }
        // A one-pixel box (xmin == xmax) is sound in the devkit's +1 convention.
        if (v[2] < v[0] - shift || v[3] < v[1] - shift)
          return Fail(fmt::format("box has a negative size (xmin {}, ymin {}, xmax {}, ymax {})", tokens[2], tokens[3],
                                  tokens[4], tokens[5]),
                      path, where);
        table.Add(image, category->id, score, Box{v[0] - shift, v[1] - shift, v[2], v[3]});
        return {};
      });
}

}  // namespace

const Category* VocDetectionClass(const fs::path& file, const Dataset& truth) {
  const std::string stem = file.stem().string();
  const Category* best = nullptr;
  for (const Category& c : truth.categories) {
    const size_t n = c.name.size();
    if (n == 0 || n > stem.size() || stem.compare(stem.size() - n, n, c.name) != 0) continue;
    if (n < stem.size() && stem[stem.size() - n - 1] != '_') continue;
    if (!best || n > best->name.size()) best = &c;
  }
  return best;
}

bool LooksLikeVocDetections(const fs::path& path, const Dataset& truth) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return IsTextFile(path) && VocDetectionClass(path, truth) != nullptr;
  const std::unordered_map<std::string, int64_t> by_stem = SampleIndexByStem(truth);
  bool any = false;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    if (!IsTextFile(entry.path())) continue;
    if (!VocDetectionClass(entry.path(), truth) || by_stem.count(entry.path().stem().string())) return false;
    any = true;
  }
  return any;
}

Result<DetectionTable> ReadVocDetections(const fs::path& path, const Dataset& truth, const ReadOptions& options,
                                         Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, DetectionFiles(path));
  return ReadDetectionFiles(files, truth, options, report, ReadFileLines);
}

Status WriteVocDetections(const Dataset& detections, const fs::path& folder, VocOffset offset, Report& report) {
  const double shift = offset == VocOffset::kOneBased ? 1 : 0;
  std::map<int, std::string> lines;
  std::unordered_set<std::string> stems;
  int64_t unscored = 0;
  for (const Sample& sample : detections.samples) {
    const std::string stem = sample.Stem();
    if (!stems.insert(stem).second) {
      return Fail(fmt::format("two images share the stem '{}': VOC detection files name images by stem", stem),
                  sample.image_path);
    }
    for (const Object& o : sample.objects) {
      if (!o.score) {
        ++unscored;
        continue;
      }
      const Box b = o.bbox ? *o.bbox : BoundingBox(o.geometry);
      std::string& out = lines[o.category_id];
      out += stem;
      AppendNumber(out, *o.score, ' ');
      AppendNumber(out, b.x0 + shift, ' ');
      AppendNumber(out, b.y0 + shift, ' ');
      AppendNumber(out, b.x1, ' ');
      AppendNumber(out, b.y1, ' ');
      out += '\n';
    }
  }
  if (unscored) report.Count("objects without a score left out of the VOC detection files", unscored);
  for (const auto& [id, text] : lines) {
    const std::string name = detections.CategoryName(id);
    // The VOC devkit reads "comp4_det_test_<class>.txt" split at spaces, so no spaces either.
    std::string why = UnsafeFileNameReason(name);
    if (why.empty() && name.find(' ') != std::string::npos) why = "it contains a space";
    if (!why.empty())
      return Fail(fmt::format("class name '{}' cannot name a VOC detection file: {}", Printable(name), why), folder);
    GRASPKIT_RETURN_IF_ERROR(WriteFile(folder / ("comp4_det_test_" + name + ".txt"), text));
  }
  return {};
}

}  // namespace graspkit::formats
