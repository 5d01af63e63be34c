// SPDX-License-Identifier: MIT
// Where a COCO instances file's images are, from the file's place in its folder layout.
// Private to formats/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/report.h"

namespace graspkit::formats {

// The split name of files without one (Datumaro's and CVAT's "default" subset).
inline constexpr const char* kCocoDefaultSplit = "default";

struct CocoFileLayout {
  std::filesystem::path image_root;  // folder file_name is relative to
  std::string split;                 // "val2017" for instances_val2017.json; empty for "default" or none
};

// For <d>/annotations/instances_<split>.json: the first folder that exists of
// <d>/images/<split> (Datumaro), <d>/<split> (COCO), <d>/images; else <d>. For
// <d>/<name>.json: <d>/images if it exists, else <d>. The split is taken from an
// "instances_<split>" file stem wherever the file is.
CocoFileLayout CocoLayoutOf(const std::filesystem::path& json_file);

struct CocoWriteOptions;
// FormatPreparedCoco (formats/coco.h) of some samples of `dataset` (its categories and
// attributes), without copying them; `file_names`, when not empty, are their file names.
// The text comes in blocks of about a megabyte, to be written one after the other.
std::vector<std::string> FormatPreparedCocoPart(const Dataset& dataset, std::vector<const Sample*> samples,
                                                std::vector<std::string> file_names, const CocoWriteOptions& options,
                                                Report& report);
// The same of every sample: FormatPreparedCoco's text, in blocks.
std::vector<std::string> FormatPreparedCocoBlocks(const Dataset& dataset, const CocoWriteOptions& options,
                                                  Report& report);

}  // namespace graspkit::formats
