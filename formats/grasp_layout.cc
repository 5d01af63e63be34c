// SPDX-License-Identifier: MIT
// Folder layouts and registry entries of the grasp-list formats (formats/grasp_lists.h).
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "core/files.h"
#include "formats/layout_support.h"
#include "formats/grasp_lists.h"
#include "formats/image_folder.h"
#include "formats/image_size.h"
#include "formats/read_support.h"
#include "formats/text_lines.h"
#include "formats/text_numbers.h"
#include "formats/write_support.h"

namespace graspkit::formats {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Label files of a grasp format: `path` itself, or every file below it whose name ends
// with `suffix` (sorted).
Result<std::vector<fs::path>> LabelFiles(const fs::path& path, const std::string& suffix) {
  if (!IsDir(path)) return std::vector<fs::path>{path};
  GRASPKIT_TRY(const std::vector<fs::path> all, ListFiles(path, {".txt"}, Recurse::kYes));
  std::vector<fs::path> files;
  for (const fs::path& f : all)
    if (EndsWith(f.filename().string(), suffix)) files.push_back(f);
  if (files.empty()) return Fail("no *" + suffix + " files", path);
  return files;
}

// A walk that stops at the first match, without listing and sorting the tree: detection
// runs every detector over datasets of thousands of files.
int DetectBySuffix(const fs::path& path, const std::string& suffix) {
  if (!IsDir(path)) return EndsWith(path.filename().string(), suffix) ? 50 : 0;
  bool found = false;  // the suffixes end in ".txt", so the name alone decides
  (void)WalkFiles(path, [&](const std::string&, std::string_view name) {
    found = name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
    return !found;
  });
  return found ? 90 : 0;
}

// The image named `stem` (any image extension) beside label files, as expected with the
// extension `preferred` when absent; each folder is listed once.
class ImagesBeside {
 public:
  fs::path Find(const fs::path& folder, const std::string& stem, const std::string& preferred) {
    auto it = folders_.find(folder);
    if (it == folders_.end()) it = folders_.emplace(folder, ImageFolder(folder)).first;
    return folder / it->second.Find(stem).value_or(stem + preferred);
  }

 private:
  std::map<fs::path, ImageFolder> folders_;
};


// The grasps to write for a sample: objects with Grasp geometry, and objects' grasps.
struct SampleGrasps {
  std::vector<Grasp> positive, negative;
};
SampleGrasps GraspsOf(const Sample& sample, const Dataset& dataset, int64_t& carried, Report& report,
                      const std::string& format) {
  SampleGrasps out;
  for (const Object& object : sample.objects) {
    if (const auto* grasp = std::get_if<Grasp>(&object.geometry)) {
      (dataset.CategoryName(object.category_id) == "negative" ? out.negative : out.positive).push_back(*grasp);
    } else {
      report.Count(std::string(KindName(KindOf(object.geometry))) + " objects not representable in " + format +
                   ": dropped (their grasps are written)");
    }
    carried += static_cast<int64_t>(object.grasps.size());
    out.positive.insert(out.positive.end(), object.grasps.begin(), object.grasps.end());
  }
  return out;
}

// Every geometry kind is "held" so that PrepareForWrite keeps objects whose grasps
// (Object::grasps) are written; the writers count the objects themselves as dropped.
Capabilities GraspCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kBox,      GeometryKind::kRotatedBox, GeometryKind::kPolygon,
                   GeometryKind::kMask,     GeometryKind::kPolyline,   GeometryKind::kPointSet,
                   GeometryKind::kCircle,   GeometryKind::kGrasp};
  caps.grasps = true;
  return caps;
}

// One grasp object per grasp, of `category`.
void AddGrasps(const std::vector<Grasp>& grasps, int category, Sample& sample) {
  for (const Grasp& grasp : grasps) {
    Object object;
    object.category_id = category;
    object.geometry = grasp;
    sample.objects.push_back(std::move(object));
  }
}

// Cornell's pcdNNNN base of a sample: from an image named pcdNNNNr, else numbered.
std::string CornellBase(const Sample& sample, size_t index, int64_t& renamed) {
  static const std::regex kName("pcd\\d+r");
  const std::string stem = sample.Stem();
  if (std::regex_match(stem, kName)) return stem.substr(0, stem.size() - 1);
  ++renamed;
  return fmt::format("pcd{:04d}", index);
}

}  // namespace

// ---- Cornell ------------------------------------------------------------------------

int DetectCornell(const fs::path& path) { return DetectBySuffix(path, "cpos.txt"); }

Result<Dataset> ReadCornell(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path, "cpos.txt"));
  Dataset dataset;
  dataset.root = IsDir(path) ? path : (path.parent_path().empty() ? fs::path(".") : path.parent_path());
  ClassResolver classes(options.class_names, dataset);
  ImagesBeside images;
  int nan_blocks = 0;
  for (const fs::path& cpos : files) {
    const std::string name = cpos.filename().string();
    const std::string base = name.substr(0, name.size() - std::string("cpos.txt").size());
    Sample sample;
    const fs::path image = images.Find(cpos.parent_path(), base + "r", ".png");
    sample.image_path = image.lexically_relative(dataset.root).generic_string();
    auto read_sample = [&]() -> Status {
      GRASPKIT_RETURN_IF_ERROR(FillImageSize(sample, image, report));
      for (const char* kind : {"cpos.txt", "cneg.txt"}) {
        const fs::path file = cpos.parent_path() / (base + kind);
        std::error_code ec;
        if (!fs::exists(file, ec)) continue;
        GRASPKIT_TRY(const std::string text, ReadFile(file));
        GRASPKIT_TRY(const std::vector<Grasp> grasps, ParseCornellRectangles(text, file.string(), nan_blocks));
        const char* category = std::string(kind) == "cpos.txt" ? "positive" : "negative";
        GRASPKIT_TRY(const std::optional<int> id, classes.Resolve(category, file.string(), [] { return std::string(); }));
        if (id) AddGrasps(grasps, *id, sample);
      }
      return {};
    };
    GRASPKIT_TRY(const bool kept, KeepOrSkip(read_sample(), options.lenient, report));
    if (kept) dataset.samples.push_back(std::move(sample));
  }
  report.Count("Cornell rectangles with a NaN corner skipped (whole 4-line blocks)", nan_blocks);
  return dataset;
}

Result<std::vector<ImagePlacement>> WriteCornell(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions&, Report& report) {
  std::vector<ImagePlacement> placements;
  std::set<std::string> taken;
  int64_t renamed = 0, carried = 0, not_png = 0;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& sample = dataset.samples[i];
    std::string base = CornellBase(sample, i, renamed);
    if (!taken.insert(base).second) return Fail("two samples would both be written as '" + base + "'", target.target);
    const SampleGrasps grasps = GraspsOf(sample, dataset, carried, report, "Cornell");
    GRASPKIT_RETURN_IF_ERROR(
        WriteFile(target.staging / (base + "cpos.txt"), FormatCornellRectangles(grasps.positive)));
    if (!grasps.negative.empty())
      GRASPKIT_RETURN_IF_ERROR(
          WriteFile(target.staging / (base + "cneg.txt"), FormatCornellRectangles(grasps.negative)));
    const std::string ext = ImageExtension(sample);
    not_png += LowerExtension(ext) != ".png";
    if (HasImage(sample)) placements.push_back({i, base + "r" + ext});
  }
  GRASPKIT_RETURN_IF_ERROR(MakeFolder(target.staging));
  report.Count("samples renamed to Cornell's pcdNNNN names", renamed);
  report.Count("grasps on objects written as Cornell positive rectangles", carried);
  report.Count("images that are not PNG (Cornell readers look for pcd*r.png)", not_png);
  return placements;
}

Capabilities CornellCapabilities() { return GraspCapabilities(); }

// ---- Jacquard -----------------------------------------------------------------------

int DetectJacquard(const fs::path& path) { return DetectBySuffix(path, "_grasps.txt"); }

Result<Dataset> ReadJacquard(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path, "_grasps.txt"));
  Dataset dataset;
  dataset.root = IsDir(path) ? path : (path.parent_path().empty() ? fs::path(".") : path.parent_path());
  ClassResolver classes(options.class_names, dataset);
  ImagesBeside images;
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    const std::string base = name.substr(0, name.size() - std::string("_grasps.txt").size());
    Sample sample;
    const fs::path image = images.Find(file.parent_path(), base + "_RGB", ".png");
    sample.image_path = image.lexically_relative(dataset.root).generic_string();
    auto read_sample = [&]() -> Status {
      GRASPKIT_RETURN_IF_ERROR(FillImageSize(sample, image, report));
      GRASPKIT_TRY(const std::string text, ReadFile(file));
      GRASPKIT_TRY(const std::vector<Grasp> grasps, ParseJacquardGrasps(text, file.string()));
      GRASPKIT_TRY(const std::optional<int> id, classes.Resolve("grasp", file.string(), [] { return std::string(); }));
      if (id) AddGrasps(grasps, *id, sample);
      return {};
    };
    GRASPKIT_TRY(const bool kept, KeepOrSkip(read_sample(), options.lenient, report));
    if (kept) dataset.samples.push_back(std::move(sample));
  }
  return dataset;
}

Result<std::vector<ImagePlacement>> WriteJacquard(const Dataset& dataset, const WriteTarget& target,
                                                  const WriteOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<std::string> names, OutputNames(dataset, options.six_digit_names, target));
  std::vector<ImagePlacement> placements;
  int64_t carried = 0, negatives = 0;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& sample = dataset.samples[i];
    std::string base = names[i];
    if (EndsWith(base, "_RGB")) base.resize(base.size() - 4);
    const SampleGrasps grasps = GraspsOf(sample, dataset, carried, report, "Jacquard");
    negatives += static_cast<int64_t>(grasps.negative.size());
    GRASPKIT_RETURN_IF_ERROR(WriteFile(target.staging / (base + "_grasps.txt"), FormatJacquardGrasps(grasps.positive)));
    if (HasImage(sample)) placements.push_back({i, base + "_RGB" + ImageExtension(sample)});
  }
  GRASPKIT_RETURN_IF_ERROR(MakeFolder(target.staging));
  report.Count("grasps on objects written as Jacquard grasps", carried);
  report.Count("negative grasps dropped (Jacquard lists good grasps only)", negatives);
  return placements;
}

Capabilities JacquardCapabilities() { return GraspCapabilities(); }

// ---- box list -----------------------------------------------------------------------

namespace {

// Whether a text file's first lines read as a box list.
bool LooksLikeBoxList(const fs::path& file) {
  const std::string head = ReadHead(file);
  bool any = false, bad = false;
  std::vector<std::string_view> tokens;
  (void)ForEachLine(head, [&](std::string_view line, int) -> Status {
    SplitTokens(line, tokens);
    bool ok = !tokens.empty() && IsImageExtension(LowerExtension(fs::path(std::string(tokens[0])))) &&
              (tokens.size() - 1) % 5 == 0;
    for (size_t i = 1; ok && i < tokens.size(); i += 5)
      for (int k = 1; ok && k <= 4; ++k) ok = ParseDouble(tokens[i + k]).has_value();
    any = any || ok;
    bad = bad || !ok;
    return {};
  });
  return any && !bad;
}

Result<std::vector<fs::path>> BoxListFiles(const fs::path& path) {
  if (!IsDir(path)) return std::vector<fs::path>{path};
  GRASPKIT_TRY(const std::vector<fs::path> all, ListFiles(path, {".txt"}));
  std::vector<fs::path> files;
  for (const fs::path& f : all)
    if (LooksLikeBoxList(f)) files.push_back(f);
  if (files.empty()) return Fail("no box-list .txt files (\"image class x1 y1 x2 y2 ...\" lines)", path);
  return files;
}

constexpr const char* kNoSplitList = "boxes";

}  // namespace

int DetectBoxList(const fs::path& path) {
  if (!IsDir(path)) return LowerExtension(path) == ".txt" && LooksLikeBoxList(path) ? 50 : 0;
  auto files = BoxListFiles(path);
  return files ? 60 : 0;
}

Result<Dataset> ReadBoxList(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, BoxListFiles(path));
  Dataset dataset;
  dataset.root = IsDir(path) ? path : (path.parent_path().empty() ? fs::path(".") : path.parent_path());
  ClassResolver classes(options.class_names, dataset);
  for (const fs::path& file : files) {
    const std::string split = IsDir(path) && file.stem() != kNoSplitList ? file.stem().string() : "";
    GRASPKIT_TRY(const std::string text, ReadFile(file));
    Result<std::vector<BoxListEntry>> entries = ParseBoxList(text, file.string());
    if (!entries) return tl::unexpected(entries.error());
    for (BoxListEntry& entry : *entries) {
      Sample sample;
      sample.image_path = entry.image;
      sample.split = split;
      auto read_sample = [&]() -> Status {
        GRASPKIT_RETURN_IF_ERROR(FillImageSize(sample, dataset.root / entry.image, report));
        for (const auto& [name, box] : entry.boxes) {
          GRASPKIT_TRY(const std::optional<int> id, classes.Resolve(name, file.string(), [&] { return LinePlace(entry.line); }));
          if (!id) continue;
          Object object;
          object.category_id = *id;
          object.geometry = box;
          sample.objects.push_back(std::move(object));
        }
        return {};
      };
      GRASPKIT_TRY(const bool kept, KeepOrSkip(read_sample(), options.lenient, report));
      if (kept) dataset.samples.push_back(std::move(sample));
    }
  }
  return dataset;
}

Result<std::vector<ImagePlacement>> WriteBoxList(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<std::string> names, OutputNames(dataset, options.six_digit_names, target));
  const bool single_file = LowerExtension(target.target) == ".txt";
  std::map<std::string, std::string> lists;
  std::vector<ImagePlacement> placements;
  int64_t splits_in_one_file = 0;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& sample = dataset.samples[i];
    // A single list keeps the image paths as they are; a folder holds the images itself.
    const std::string image = single_file ? sample.image_path : names[i] + ImageExtension(sample);
    const std::string list = single_file || sample.split.empty() ? kNoSplitList : sample.split;
    splits_in_one_file += single_file && !sample.split.empty();
    lists[list] += FormatBoxListLine(sample, image, dataset, report);
    if (!single_file && HasImage(sample)) placements.push_back({i, image});
  }
  report.Count("sample splits dropped (one box-list file holds one split)", splits_in_one_file);
  if (single_file) {
    GRASPKIT_RETURN_IF_ERROR(WriteFile(target.staging, lists[kNoSplitList]));
    if (options.images != ImageMode::kNone)
      report.Count("images not placed (a single box-list file: write to a folder for that)",
                   static_cast<int64_t>(dataset.samples.size()));
    return placements;
  }
  if (lists.empty()) lists[kNoSplitList] = "";
  for (const auto& [list, text] : lists)
    GRASPKIT_RETURN_IF_ERROR(WriteFile(target.staging / (list + ".txt"), text));
  return placements;
}

Capabilities BoxListCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kBox};
  caps.splits = true;
  return caps;
}

}  // namespace graspkit::formats
