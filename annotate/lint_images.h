// SPDX-License-Identifier: MIT
// Lint checks of the images behind the labels, from their headers only (annotate/
// image_header.h): missing or unreadable files, sizes that disagree with the labels,
// EXIF quarter turns, and the same picture stored twice across splits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "annotate/lint_finding.h"
#include "annotate/lint_source.h"

namespace graspkit::annotate {

// What lint learned of one sample's image.
struct ImageFacts {
  std::filesystem::path file;  // empty when the image is embedded in the label
  bool readable = false;
  int width = 0;   // the size shapes are measured in: the label's, else the displayed one
  int height = 0;
  int64_t file_bytes = -1;
  uint64_t prefix_hash = 0;  // of the first 4 KiB (annotate/image_header.h)
};

// Reads every sample's image header (in parallel) and appends image findings. With
// `decode`, images are also decoded in full (OpenCV), catching corrupt pixel data.
std::vector<ImageFacts> CheckImages(const LintSource& source, bool decode, std::vector<Finding>& out);

// The same bytes stored under two image paths: an error when the two samples sit in
// different splits (the test set leaks into training), else a warning. Only files of
// equal size whose first 4 KiB hash alike are read again (in full, to compare), so a
// dataset of distinct images costs no extra reads.
void CheckDuplicateImages(const LintSource& source, const std::vector<ImageFacts>& facts, std::vector<Finding>& out);

}  // namespace graspkit::annotate
