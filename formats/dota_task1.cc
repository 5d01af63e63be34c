// SPDX-License-Identifier: MIT
// DOTA Task1 detection files (formats/dota.h): Task1_<class>.txt, one line per detection.
#include <map>

#include "core/files.h"
#include "core/geometry_ops.h"
#include "formats/derive.h"
#include "formats/dota.h"
#include "formats/read_support.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

namespace {

constexpr const char* kTask1Prefix = "Task1_";

Result<std::vector<fs::path>> Task1Files(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    if (!fs::exists(path, ec)) return Fail("no such file or folder", path);
    return std::vector<fs::path>{path};
  }
  GRASPKIT_TRY(const std::vector<fs::path> all, ListFiles(path, {".txt"}));
  std::vector<fs::path> files;
  for (const fs::path& f : all)
    if (f.filename().string().rfind(kTask1Prefix, 0) == 0) files.push_back(f);
  if (files.empty()) return Fail("no Task1_<class>.txt files", path);
  return files;
}

Status ReadTask1File(const fs::path& file, const Dataset& truth,
                     const std::unordered_map<std::string, int64_t>& by_stem, const ReadOptions& options,
                     DetectionTable& table, Report& report) {
  const std::string path = file.string();
  std::string class_name = file.stem().string();
  if (class_name.rfind(kTask1Prefix, 0) != 0) return Fail("not a Task1_<class>.txt file name", file);
  class_name = class_name.substr(std::string(kTask1Prefix).size());
  const Category* category = truth.FindCategory(class_name);
  if (!category) return Fail("class '" + class_name + "' (from the file name) is not in the ground truth", file);
  return ForEachDetectionLine(
      file, 10, "8 coordinates", by_stem, options, report,
      [&](const std::vector<std::string_view>& tokens, uint32_t image, double score, const std::string& where) -> Status {
        std::vector<Point> quad(4);
        for (int i = 0; i < 4; ++i) {
          GRASPKIT_TRY(quad[i].x, ParseFinite(tokens[2 + 2 * i], path, where));
          GRASPKIT_TRY(quad[i].y, ParseFinite(tokens[3 + 2 * i], path, where));
        }
        const Box box = BoundingBox(quad);
        table.Add(image, category->id, score, box, Polygon{{std::move(quad)}});
        return {};
      });
}

}  // namespace

Result<DetectionTable> ReadDotaTask1(const fs::path& path, const Dataset& truth, const ReadOptions& options,
                                     Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, Task1Files(path));
  return ReadDetectionFiles(files, truth, options, report, ReadTask1File);
}

Result<Dataset> ReadDotaTask1Dataset(const fs::path& path, const Dataset& truth, const ReadOptions& options,
                                     Report& report) {
  GRASPKIT_TRY(const DetectionTable table, ReadDotaTask1(path, truth, options, report));
  return table.ToDataset(truth);
}

Status WriteDotaTask1(const Dataset& detections, const fs::path& folder, Report& report) {
  // Only the geometry is brought down to quadrilaterals: flags, splits and attributes are
  // not a detection file's business, so they are neither written nor counted as lost.
  Capabilities caps = DotaCapabilities();
  caps.difficult = caps.truncated = caps.occluded = caps.iscrowd = caps.group_id = caps.track_id = true;
  caps.score = caps.keypoints = caps.grasps = true;
  caps.object_attributes = caps.sample_attributes = caps.dataset_attributes = caps.category_attributes = true;
  caps.image_data = true;
  const Dataset prepared = PrepareForWrite(detections, caps, Format::kDota, report);
  std::map<int, std::string> lines;
  int64_t unscored = 0;
  for (const Sample& sample : prepared.samples) {
    const std::string id = sample.Stem();
    for (const Object& object : sample.objects) {
      if (!object.score) {
        ++unscored;
        continue;
      }
      std::string& out = lines[object.category_id];
      out += id + " " + FormatNumber(*object.score);
      for (const Point& p : std::get<Polygon>(object.geometry).rings[0])
        out.append(" ").append(FormatNumber(p.x)).append(" ").append(FormatNumber(p.y));
      out += "\n";
    }
  }
  report.Count("objects without a score left out of the Task1 files", unscored);
  for (const auto& [category, text] : lines)
    if (const std::string why = UnsafeFileNameReason(prepared.CategoryName(category)); !why.empty())
      return Fail("class '" + Printable(prepared.CategoryName(category)) + "' cannot name a Task1_<class>.txt file: " + why,
                  folder);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), folder);
  for (const auto& [category, text] : lines)
    GRASPKIT_RETURN_IF_ERROR(WriteFile(folder / (kTask1Prefix + prepared.CategoryName(category) + ".txt"), text));
  return {};
}

}  // namespace graspkit::formats
