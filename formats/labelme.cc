// SPDX-License-Identifier: MIT
// LabelMe folders (formats/labelme.h): detection, reading all files, writing all files.
#include "formats/labelme.h"

#include <fstream>
#include <mutex>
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

// Reads `files` in order as Read() does: parsed in parallel a chunk at a time (so that
// parse trees of the whole folder are never alive at once), then settled in order (bad
// files skipped or failing, categories assigned). `keep(file_index, sample)` takes each
// sample read.
template <typename Keep>
Status SettleLabelMeFiles(const std::vector<fs::path>& files, const ReadOptions& options, ClassResolver& classes,
                          Report& report, Keep&& keep) {
  constexpr size_t kChunk = 256;
  int64_t ignored = 0;
  for (size_t begin = 0; begin < files.size(); begin += kChunk) {
    const size_t end = std::min(files.size(), begin + kChunk);
    std::vector<Result<ParsedLabelMe>> parsed(end - begin, Fail("not read"));
    std::vector<Report> reports(end - begin);
    tbb::parallel_for(begin, end, [&](size_t i) {
      Result<std::string> bytes = ReadFile(files[i]);
      parsed[i - begin] = bytes ? ParseLabelMe(*bytes, files[i].string(), files[i].parent_path(), options.lenient,
                                               reports[i - begin])
                                : Result<ParsedLabelMe>(tl::unexpected(bytes.error()));
    });
    for (size_t i = begin; i < end; ++i) {
      Result<ParsedLabelMe>& file = parsed[i - begin];
      if (!file) {
        if (!options.lenient) return tl::unexpected(file.error());
        NoteSkipped(file.error(), report);
        continue;
      }
      report.Merge(reports[i - begin]);
      for (const Error& e : file->skipped) NoteSkipped(e, report);
      GRASPKIT_RETURN_IF_ERROR(AssignCategories(
          file->sample, file->class_names, classes, files[i].string(), [&](size_t k) { return file->wheres[k]; },
          options.lenient, report, ignored));
      keep(i, std::move(file->sample));
    }
  }
  report.Count(std::string("objects labelled ") + kIgnoreLabel + " left out", ignored);
  return {};
}

fs::path RootOf(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// A LabelMe folder read a file at a time (formats/sample_source.h).
class LabelMeSource : public SampleSource {
 public:
  LabelMeSource(const fs::path& path, const ReadOptions& options) : options_(options) {
    format_ = Format::kLabelMe;
    header_.root = RootOf(path);
    classes_.emplace(options.class_names, header_);
  }

  Status Scan(const std::vector<fs::path>& files, Report& report) {
    return SettleLabelMeFiles(files, options_, *classes_, report, [&](size_t i, Sample&& sample) {
      files_.push_back(files[i]);
      image_paths_.push_back(std::move(sample.image_path));
    });
  }

  // The file again, as the scan read it (its counts were taken then).
  Result<Sample> Take(size_t index) override {
    if (index >= files_.size()) return Fail("no sample " + std::to_string(index));
    const fs::path& file = files_[index];
    GRASPKIT_TRY(const std::string bytes, ReadFile(file));
    Report again;
    GRASPKIT_TRY(ParsedLabelMe parsed, ParseLabelMe(bytes, file.string(), file.parent_path(), options_.lenient, again));
    int64_t ignored = 0;
    {
      const std::lock_guard<std::mutex> lock(classes_mutex_);
      GRASPKIT_RETURN_IF_ERROR(AssignCategories(
          parsed.sample, parsed.class_names, *classes_, file.string(), [&](size_t k) { return parsed.wheres[k]; },
          options_.lenient, again, ignored));
    }
    if (parsed.sample.image_path != image_paths_[index])
      return Fail("the file changed while it was being read (its image path is not the one first read)", file);
    return std::move(parsed.sample);
  }

  bool streams() const override { return true; }

 private:
  const ReadOptions options_;
  std::optional<ClassResolver> classes_;  // over header_, complete after the scan
  std::mutex classes_mutex_;
  std::vector<fs::path> files_;  // of the samples kept, in order
};

}  // namespace

Result<Dataset> ReadLabelMe(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path));
  Dataset dataset;
  dataset.root = RootOf(path);
  ClassResolver classes(options.class_names, dataset);
  GRASPKIT_RETURN_IF_ERROR(SettleLabelMeFiles(files, options, classes, report, [&](size_t, Sample&& sample) {
    dataset.samples.push_back(std::move(sample));
  }));
  return dataset;
}

Result<std::unique_ptr<SampleSource>> OpenLabelMeSource(const fs::path& path, const ReadOptions& options,
                                                        Report& report) {
  GRASPKIT_TRY(const std::vector<fs::path> files, LabelFiles(path));
  auto source = std::make_unique<LabelMeSource>(path, options);
  GRASPKIT_RETURN_IF_ERROR(source->Scan(files, report));
  return source;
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
