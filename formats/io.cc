// SPDX-License-Identifier: MIT
// Detect, Read and Write (formats/format.h): dispatch through the registry, staging of
// outputs, image placement and the effective-configuration file.
#include "formats/io.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <string_view>

#include <tbb/parallel_for.h>

#include "formats/registry.h"
#include "formats/write_support.h"

namespace graspkit::formats {
namespace {

// The file of sample i's image (formats/write_support.h ImageSource); empty: none.
using ImageFileOf = std::function<fs::path(size_t sample)>;

// Fails on the first sample whose image is needed but is neither on disk nor embedded.
Status CheckImagesExist(const Dataset& dataset, const ImageFileOf& image_file) {
  for (size_t i = 0; i < dataset.samples.size(); ++i)
    GRASPKIT_RETURN_IF_ERROR(CheckImageExists(image_file(i), dataset.samples[i]));
  return {};
}

Status PlaceImages(const Dataset& dataset, const ImageFileOf& image_file, const std::vector<ImagePlacement>& placements,
                   const fs::path& staging, ImageMode mode, Report& report) {
  if (mode == ImageMode::kNone) return {};
  // Counted before placing: a moved image is no longer at its source.
  int64_t embedded = 0, absent = 0;
  for (const ImagePlacement& p : placements) {
    const Sample& sample = dataset.samples[p.sample];
    if (ImageFromLabels(image_file(p.sample))) ++embedded;
    if (sample.image_path.empty() && sample.embedded_image.empty()) ++absent;
  }
  std::vector<Status> results(placements.size());
  tbb::parallel_for(size_t{0}, placements.size(), [&](size_t i) {
    const Sample& sample = dataset.samples[placements[i].sample];
    results[i] = PlaceImage(image_file(placements[i].sample), sample, staging / placements[i].dest, mode);
  });
  for (const Status& status : results)
    if (!status) return status;
  CountPlacedImages(mode, static_cast<int64_t>(placements.size()) - embedded, embedded - absent, report);
  return {};
}

Status WriteFrom(const Dataset& dataset, const ImageFileOf& image_file, const fs::path& out, const WriteOptions& options,
                 const nlohmann::ordered_json& config, const BeforeCommit& before_commit, Report& report) {
  GRASPKIT_TRY(const FormatEntry* entry, EntryFor(options.format, "write"));
  for (size_t i = 0; i < dataset.samples.size(); ++i) GRASPKIT_RETURN_IF_ERROR(CheckSplitName(dataset.samples[i], i));
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, options.overwrite));
  // The configuration belongs to the output: replaced with it.
  GRASPKIT_TRY(AtomicOutput config_output, AtomicOutput::Create(ConfigPathFor(out), Overwrite::kYes));
  if (options.images != ImageMode::kNone) GRASPKIT_RETURN_IF_ERROR(CheckImagesExist(dataset, image_file));

  Report local;
  // Most conversions change something; when nothing needs to, the copy is skipped.
  const Capabilities caps = entry->capabilities();
  std::optional<Dataset> copy;
  if (!FitsAlready(dataset, caps, options.format)) copy = PrepareForWrite(dataset, caps, options.format, local);
  const Dataset& prepared = copy ? *copy : dataset;  // the same samples in the same order
  GRASPKIT_TRY(const std::vector<ImagePlacement> placements,
               entry->write(prepared, WriteTarget{output.staging(), out}, options, local));
  GRASPKIT_RETURN_IF_ERROR(PlaceImages(prepared, image_file, placements, output.staging(), options.images, local));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(config_output.staging(), config.dump(2) + "\n"));
  if (before_commit) GRASPKIT_RETURN_IF_ERROR(before_commit(output.staging(), local));
  GRASPKIT_RETURN_IF_ERROR(output.Commit());
  GRASPKIT_RETURN_IF_ERROR(config_output.Commit());

  report.figures()["output"] = out.string();
  report.figures()["to"] = FormatName(options.format);
  report.figures()["samples_written"] = prepared.samples.size();
  report.figures()["objects_written"] = prepared.ObjectCount();
  report.Merge(local);
  return {};
}

}  // namespace

const char* ImageModeName(ImageMode mode) {
  switch (mode) {
    case ImageMode::kCopy: return "copy";
    case ImageMode::kLink: return "link";
    case ImageMode::kNone: return "none";
    case ImageMode::kMove: return "move";
  }
  return "unknown";
}

Result<ImageMode> ParseImageMode(const std::string& name) {
  for (ImageMode mode : {ImageMode::kCopy, ImageMode::kLink, ImageMode::kNone})
    if (name == ImageModeName(mode)) return mode;
  return Fail("unknown image mode '" + name + "' (expected copy, link or none)");
}

const char* CocoRleName(CocoRle rle) {
  switch (rle) {
    case CocoRle::kAsCoco: return "as-coco";
    case CocoRle::kCompressed: return "compressed";
    case CocoRle::kUncompressed: return "uncompressed";
  }
  return "unknown";
}

Result<CocoRle> ParseCocoRle(const std::string& name) {
  for (CocoRle rle : {CocoRle::kAsCoco, CocoRle::kCompressed, CocoRle::kUncompressed})
    if (name == CocoRleName(rle)) return rle;
  return Fail("unknown COCO mask encoding '" + name + "' (expected as-coco, compressed or uncompressed)");
}

const char* VocOffsetName(VocOffset offset) { return offset == VocOffset::kOneBased ? "one" : "zero"; }

Result<VocOffset> ParseVocOffset(const std::string& name) {
  if (name == "one") return VocOffset::kOneBased;
  if (name == "zero") return VocOffset::kZeroBased;
  return Fail("unknown VOC offset '" + name + "' (expected one or zero)");
}

nlohmann::ordered_json ToJson(const ReadOptions& options) {
  nlohmann::ordered_json j;
  j["format"] = options.format ? nlohmann::ordered_json(FormatName(*options.format)) : nlohmann::ordered_json("detect");
  j["class_names"] = options.class_names;
  j["voc_offset"] = VocOffsetName(options.voc_offset);
  j["lenient"] = options.lenient;
  return j;
}

nlohmann::ordered_json ToJson(const WriteOptions& options) {
  nlohmann::ordered_json j;
  j["format"] = FormatName(options.format);
  j["images"] = ImageModeName(options.images);
  j["overwrite"] = options.overwrite == Overwrite::kYes;
  j["voc_offset"] = VocOffsetName(options.voc_offset);
  j["embed_image_data"] = options.embed_image_data;
  j["six_digit_names"] = options.six_digit_names;
  j["recompute_area"] = options.recompute_area;
  j["coco_rle"] = CocoRleName(options.coco_rle);
  if (options.format == Format::kWebDataset) {
    j["tar_bytes"] = options.tar_bytes;
    j["tar_samples"] = options.tar_samples;
  }
  return j;
}

constexpr std::string_view kConfigSuffix = ".graspkit.json";

fs::path PathBeside(const fs::path& out, const std::string& suffix) {
  const fs::path trimmed = out.has_filename() ? out : out.parent_path();  // "dst/" is the folder dst
  return trimmed.parent_path() / (trimmed.filename().string() + suffix);
}

fs::path ConfigPathFor(const fs::path& out) { return PathBeside(out, std::string(kConfigSuffix)); }

bool IsConfigPath(const fs::path& file) {
  const std::string name = file.filename().string();
  return name.size() > kConfigSuffix.size() &&
         std::string_view(name).substr(name.size() - kConfigSuffix.size()) == kConfigSuffix;
}

Result<Format> Detect(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Fail("no such file or folder", path);
  // Detectors only read, so they run at once: the Cornell and Jacquard ones each walk the
  // whole tree, which on 10,000-file datasets is most of detection's time.
  const std::vector<FormatEntry>& entries = RegisteredFormats();
  std::vector<int> scores(entries.size());
  tbb::parallel_for(
      size_t{0}, entries.size(), [&](size_t i) { scores[i] = entries[i].detect(path); }, tbb::simple_partitioner());
  int best = 0;
  std::vector<Format> winners;
  for (size_t i = 0; i < entries.size(); ++i) {
    const FormatEntry& entry = entries[i];
    const int score = scores[i];
    if (score <= 0 || score < best) continue;
    if (score > best) winners.clear();
    best = score;
    winners.push_back(entry.format);
  }
  if (winners.size() == 1) return winners.front();
  if (winners.empty())
    return Fail("cannot tell the format: no known label layout here (name it with --from FORMAT)", path);
  std::string names;
  for (Format f : winners) names += std::string(names.empty() ? "" : " or ") + FormatName(f);
  return Fail("cannot tell the format: it could be " + names + " (name it with --from FORMAT)", path);
}

Result<const FormatEntry*> ReaderFor(const fs::path& path, const ReadOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Fail("no such file or folder", path);
  Format format;
  if (options.format) {
    format = *options.format;
  } else {
    GRASPKIT_TRY(format, Detect(path));
  }
  return EntryFor(format, "read");
}

Result<Dataset> Read(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const FormatEntry* entry, ReaderFor(path, options));
  return entry->read(path, options, report);
}

Status Write(const Dataset& dataset, const fs::path& out, const WriteOptions& options, Report& report) {
  return WriteWithConfig(dataset, out, options, ToJson(options), report);
}

Status WriteWithConfig(const Dataset& dataset, const fs::path& out, const WriteOptions& options,
                       const nlohmann::ordered_json& config, Report& report) {
  return WriteFrom(
      dataset, [&dataset](size_t i) { return ImageSource(dataset.root, dataset.samples[i]); }, out, options, config,
      {}, report);
}

Status WriteWithImageFiles(const Dataset& dataset, std::span<const fs::path> image_files, const fs::path& out,
                      const WriteOptions& options, const nlohmann::ordered_json& config,
                      const BeforeCommit& before_commit, Report& report) {
  GRASPKIT_CHECK(image_files.size() == dataset.samples.size(), "one image file per sample");
  return WriteFrom(
      dataset, [image_files](size_t i) { return image_files[i]; }, out, options, config, before_commit, report);
}

}  // namespace graspkit::formats
