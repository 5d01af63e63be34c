// SPDX-License-Identifier: MIT
// LabelMe folders (formats/labelme.h): detection, reading all files, writing all files.
#include "formats/labelme.h"

#include <fstream>
#include <optional>

#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/base64.h"
#include "formats/labelme_format.h"
#include "formats/layout_support.h"
#include "formats/read_support.h"
#include "formats/sample_sink.h"
#include "formats/write_support.h"

namespace graspkit::formats {
namespace {

bool LooksLikeLabelMe(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find("\"shapes\"") != std::string::npos;
}

Result<std::vector<fs::path>> LabelFiles(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return std::vector<fs::path>{path};
  GRASPKIT_TRY(std::vector<fs::path> files, ListFiles(path, {".json"}));
  if (files.empty()) return Fail("no .json label files", path);
  return files;
}

// imagePath for a sample written to `target`: the placed image, else the source image
// (relative to the output, so labelme still finds it), else a name beside the JSON.
std::string ImagePathFor(const Dataset& dataset, const Sample& sample, const std::string& placed,
                         const WriteTarget& target) {
  if (!placed.empty()) return placed;
  std::error_code ec;
  const fs::path source = dataset.root / sample.image_path;
  if (!sample.image_path.empty() && fs::is_regular_file(source, ec)) {
    const fs::path out_dir = fs::absolute(target.target, ec);
    return fs::absolute(source, ec).lexically_normal().lexically_relative(out_dir).generic_string();
  }
  return fs::path(sample.image_path).filename().string();
}

}  // namespace

int DetectLabelMe(const fs::path& path) {
  std::error_code ec;
  const std::vector<fs::path> files =
      fs::is_directory(path, ec) ? SomeFiles(path, ".json", 1) : std::vector<fs::path>{path};
  if (files.empty() || LowerExtension(files.front()) != ".json") return 0;
  return LooksLikeLabelMe(files.front()) ? 80 : 0;
}

namespace {

fs::path RootOf(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

struct LabelMeFile {
  Result<ParsedLabelMe> parsed = Fail("not read");
  Report report;
};

LabelMeFile ParseLabelMeFile(const fs::path& file, bool lenient) {
  LabelMeFile out;
  Result<std::string> bytes = ReadFile(file);
  out.parsed = bytes ? ParseLabelMe(*bytes, file.string(), file.parent_path(), lenient, out.report)
                     : Result<ParsedLabelMe>(tl::unexpected(bytes.error()));
  return out;
}

Result<std::optional<Sample>> SettleLabelMeFile(LabelMeFile&& file, const fs::path& path, ClassResolver& classes,
                                                bool lenient, Report& report, int64_t& ignored) {
  return SettleParsedFile(file.parsed, file.report, path.string(), classes, lenient, report, ignored,
                          [&](size_t k) { return file.parsed->wheres[k]; });
}

// Settles every file in order, giving keep(file index, sample) each sample kept.
template <typename Keep>
Status ReadLabelMeFiles(const std::vector<fs::path>& files, const ReadOptions& options, ClassResolver& classes,
                        Report& report, Keep&& keep) {
  int64_t ignored = 0;
  GRASPKIT_RETURN_IF_ERROR(ParseInChunks(
      files.size(), [&](size_t i) { return ParseLabelMeFile(files[i], options.lenient); },
      [&](size_t i, LabelMeFile&& file) -> Status {
        GRASPKIT_TRY(std::optional<Sample> sample,
                     SettleLabelMeFile(std::move(file), files[i], classes, options.lenient, report, ignored));
        if (sample) keep(i, std::move(*sample));
        return {};
      }));
  report.Count(std::string("objects labelled ") + kIgnoreLabel + " left out", ignored);
  return {};
}

// What a streaming LabelMe source keeps: the files kept and the settled classes.
struct LabelMeScan {
  ReadOptions options;
  std::optional<ScannedClasses> classes;
  std::vector<fs::path> files;
};

}  // namespace

Result<Dataset> ReadLabelMe(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path));
  Dataset dataset;
  dataset.root = RootOf(path);
  ClassResolver classes(options.class_names, dataset);
  GRASPKIT_RETURN_IF_ERROR(ReadLabelMeFiles(files, options, classes, report, [&](size_t, Sample&& sample) {
    dataset.samples.push_back(std::move(sample));
  }));
  return dataset;
}

Result<std::unique_ptr<SampleSource>> OpenLabelMeSource(const fs::path& path, const ReadOptions& options,
                                                        Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path));
  auto scan = std::make_shared<LabelMeScan>();
  scan->options = options;
  scan->classes.emplace(options.class_names);
  std::vector<std::string> image_paths;
  GRASPKIT_RETURN_IF_ERROR(ReadLabelMeFiles(files, options, scan->classes->resolver(), report, [&](size_t i, Sample&& sample) {
    scan->files.push_back(files[i]);
    image_paths.push_back(std::move(sample.image_path));
  }));
  Dataset header = scan->classes->categories();
  header.root = RootOf(path);
  return MakeRereadSource(Format::kLabelMe, std::move(header), std::move(image_paths),
                          [scan](size_t index) -> Result<Sample> {
                            const fs::path& file = scan->files[index];
                            LabelMeFile parsed = ParseLabelMeFile(file, scan->options.lenient);
                            return scan->classes->SettleAgain(file, [&](ClassResolver& classes, Report& again) {
                              int64_t ignored = 0;
                              return SettleLabelMeFile(std::move(parsed), file, classes, scan->options.lenient, again,
                                                       ignored);
                            });
                          });
}

namespace {

// One JSON per sample; nothing about the whole dataset.
class LabelMeSink : public SampleSink {
 public:
  LabelMeSink(const Dataset& header, const WriteTarget& target, const WriteOptions& options)
      : header_(HeaderOf(header)), target_(target), options_(options) {}

  Result<std::optional<fs::path>> Add(size_t, const Sample& s, const std::string& name, Report& report) override {
    std::optional<fs::path> placed;
    if (options_.images != ImageMode::kNone && HasImage(s)) placed = name + ImageExtension(s);
    LabelMeImage image{ImagePathFor(header_, s, placed ? placed->string() : std::string(), target_), std::nullopt};
    if (options_.embed_image_data) {
      std::string bytes = s.embedded_image;
      if (bytes.empty()) {
        GRASPKIT_TRY(bytes, ReadFile(header_.root / s.image_path));
      }
      image.image_data = EncodeBase64(bytes);
    } else if (options_.images == ImageMode::kNone && !s.embedded_image.empty()) {
      report.Count("embedded images not written (--images none without --embed-image-data)");
    }
    GRASPKIT_RETURN_IF_ERROR(
        WriteFile(target_.staging / (name + ".json"), FormatLabelMe(s, header_, image, report).dump(2) + "\n"));
    return placed;
  }

  Status Finish(Report&) override { return MakeFolder(target_.staging); }

 private:
  const Dataset header_;  // no samples
  const WriteTarget target_;
  const WriteOptions options_;
};

}  // namespace

Result<std::unique_ptr<SampleSink>> OpenLabelMeSink(const Dataset& header, size_t, const WriteTarget& target,
                                                    const WriteOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(MakeFolder(target.staging));
  return std::make_unique<LabelMeSink>(header, target, options);
}

Result<std::vector<ImagePlacement>> WriteLabelMe(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions& options, Report& report) {
  return WriteThroughSink(OpenLabelMeSink, dataset, target, options, report);
}

Capabilities LabelMeCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kBox,      GeometryKind::kRotatedBox, GeometryKind::kPolygon,
                   GeometryKind::kMask,     GeometryKind::kPolyline,   GeometryKind::kPointSet,
                   GeometryKind::kCircle};
  caps.difficult = caps.truncated = caps.occluded = caps.iscrowd = true;
  caps.group_id = caps.track_id = caps.score = true;
  caps.object_attributes = caps.sample_attributes = true;
  caps.splits = true;
  caps.image_data = true;
  return caps;
}

}  // namespace graspkit::formats
