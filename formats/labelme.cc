// SPDX-License-Identifier: MIT
// LabelMe folders (formats/labelme.h): detection, reading all files, writing all files.
#include "formats/labelme.h"

#include <fstream>

#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/base64.h"
#include "formats/labelme_format.h"
#include "formats/read_support.h"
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

Result<Dataset> ReadLabelMe(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path));
  std::error_code ec;
  const bool folder = fs::is_directory(path, ec);
  Dataset dataset;
  dataset.root = folder ? path : (path.parent_path().empty() ? fs::path(".") : path.parent_path());

  std::vector<Result<ParsedLabelMe>> parsed(files.size(), Fail("not read"));
  std::vector<Report> reports(files.size());
  tbb::parallel_for(size_t{0}, files.size(), [&](size_t i) {
    Result<std::string> bytes = ReadFile(files[i]);
    parsed[i] = bytes ? ParseLabelMe(*bytes, files[i].string(), files[i].parent_path(), options.lenient, reports[i])
                      : Result<ParsedLabelMe>(tl::unexpected(bytes.error()));
  });

  ClassResolver classes(options.class_names, dataset);
  int64_t ignored = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    if (!parsed[i]) {
      if (!options.lenient) return tl::unexpected(parsed[i].error());
      NoteSkipped(parsed[i].error(), report);
      continue;
    }
    report.Merge(reports[i]);
    for (const Error& e : parsed[i]->skipped) NoteSkipped(e, report);
    Sample sample = std::move(parsed[i]->sample);
    GRASPKIT_RETURN_IF_ERROR(AssignCategories(
        sample, parsed[i]->class_names, classes, files[i].string(), [&](size_t k) { return parsed[i]->wheres[k]; },
        options.lenient, report, ignored));
    dataset.samples.push_back(std::move(sample));
  }
  report.Count(std::string("objects labelled ") + kIgnoreLabel + " left out", ignored);
  return dataset;
}

Result<std::vector<ImagePlacement>> WriteLabelMe(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<std::string> names, OutputNames(dataset, options.six_digit_names, target));
  std::error_code ec;
  fs::create_directories(target.staging, ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), target.staging);

  const size_t n = dataset.samples.size();
  std::vector<ImagePlacement> placements;
  std::vector<std::string> placed(n);
  for (size_t i = 0; i < n; ++i) {
    const Sample& s = dataset.samples[i];
    if (options.images == ImageMode::kNone || !HasImage(s)) continue;
    placed[i] = names[i] + ImageExtension(s);
    placements.push_back({i, placed[i]});
  }
  std::vector<Report> reports(n);
  std::vector<Status> written(n);
  tbb::parallel_for(size_t{0}, n, [&](size_t i) {
    const Sample& s = dataset.samples[i];
    LabelMeImage image{ImagePathFor(dataset, s, placed[i], target), std::nullopt};
    if (options.embed_image_data) {
      std::string bytes = s.embedded_image;
      if (bytes.empty()) {
        Result<std::string> file = ReadFile(dataset.root / s.image_path);
        if (!file) {
          written[i] = tl::unexpected(file.error());
          return;
        }
        bytes = std::move(*file);
      }
      image.image_data = EncodeBase64(bytes);
    } else if (options.images == ImageMode::kNone && !s.embedded_image.empty()) {
      reports[i].Count("embedded images not written (--images none without --embed-image-data)");
    }
    written[i] = WriteFile(target.staging / (names[i] + ".json"),
                           FormatLabelMe(s, dataset, image, reports[i]).dump(2) + "\n");
  });
  for (size_t i = 0; i < n; ++i) {
    if (!written[i]) return tl::unexpected(written[i].error());
    report.Merge(reports[i]);
  }
  return placements;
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
