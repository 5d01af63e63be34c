// SPDX-License-Identifier: MIT
// `graspkit convert` and `graspkit info` as library calls: read a dataset in one format,
// write it in another (reporting everything derived or dropped), or describe it.
#pragma once

#include <filesystem>

#include "core/report.h"
#include "core/shard.h"
#include "formats/format.h"

namespace graspkit::formats {

struct ConvertOptions {
  ReadOptions read;
  WriteOptions write;
  Shard shard;  // the samples to convert (core/shard.h); whole by default
  // Fails naming the field, its value and the rule it breaks: class names must be
  // non-empty and distinct; six_digit_names needs a VOC, roLabelImg or LabelMe output;
  // embed_image_data needs a LabelMe output.
  Status Validate() const;
};

// Reads `source` (format detected unless given) and writes it to `destination`
// atomically, with the effective options beside it (formats/io.h ConfigPathFor). Bad
// input fails before anything is written. A shard writes its share of the samples, its
// configuration recording the shard (ShardRecord) for `graspkit merge`.
Status Convert(const std::filesystem::path& source, const std::filesystem::path& destination,
               const ConvertOptions& options, Report& report);

// Reads `path` and describes it in `report`: samples, objects, per-class object and image
// counts, objects-per-image histogram, geometry kinds, image sizes, splits, flags and
// attribute keys (figures for --json, a table as text).
Status Info(const std::filesystem::path& path, const ReadOptions& options, Report& report);

// The description part of Info for a dataset already read.
void Describe(const Dataset& dataset, Report& report);

}  // namespace graspkit::formats
