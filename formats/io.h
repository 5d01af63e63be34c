// SPDX-License-Identifier: MIT
// The parts of the formats entry point (formats/format.h) that other libraries and the
// CLI need beyond Detect/Read/Write: option names and the effective-configuration file.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "formats/format.h"

namespace graspkit::formats {

// "copy", "link", "none".
const char* ImageModeName(ImageMode mode);
Result<ImageMode> ParseImageMode(const std::string& name);
const char* CocoRleName(CocoRle rle);  // as-coco, compressed, uncompressed
Result<CocoRle> ParseCocoRle(const std::string& name);
// "one" (VOC devkit, 1-based inclusive) and "zero" (integers as continuous coordinates).
const char* VocOffsetName(VocOffset offset);
Result<VocOffset> ParseVocOffset(const std::string& name);

nlohmann::ordered_json ToJson(const ReadOptions& options);
nlohmann::ordered_json ToJson(const WriteOptions& options);

// "<out><suffix>" beside `out` (a trailing '/' names the same folder): where an output's
// companions go (its configuration, augment's previews, composite's stacking graphs).
std::filesystem::path PathBeside(const std::filesystem::path& out, const std::string& suffix);

// The effective-configuration file written beside every output: "<out>.graspkit.json".
std::filesystem::path ConfigPathFor(const std::filesystem::path& out);
// Whether `file` is named as such a file (JSON, never a dataset: detectors skip it).
bool IsConfigPath(const std::filesystem::path& file);

// Write() with the configuration to record beside the output (a command's full
// options, seed included); Write() records ToJson(options).
Status WriteWithConfig(const Dataset& dataset, const std::filesystem::path& out, const WriteOptions& options,
                       const nlohmann::ordered_json& config, Report& report);

// Called with the staging path of a complete output just before it is committed.
using BeforeCommit = std::function<Status(const std::filesystem::path& staging, Report& report)>;

// WriteWithConfig of a dataset whose images are not at root / image_path: sample i's
// image is the file image_files[i] (`graspkit merge`: in each part's own output; empty:
// none); writers that look at image files themselves (LabelMe's imagePath with images
// none) see dataset.root. `before_commit` (optional) may change the staged output last.
Status WriteWithImageFiles(const Dataset& dataset, std::span<const std::filesystem::path> image_files,
                      const std::filesystem::path& out, const WriteOptions& options,
                      const nlohmann::ordered_json& config, const BeforeCommit& before_commit, Report& report);

}  // namespace graspkit::formats
