// SPDX-License-Identifier: MIT
// `graspkit lint`: checks a dataset before it trains anything, and repairs what has a
// safe repair. Every finding names its file and place (annotate/lint_finding.h); the
// checks are listed with their codes in docs/annotate.md.
//
// Speed: each annotation file is read and parsed once, and images are measured from
// their headers (no decoding unless decode_images), so lint is bounded by those reads.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "annotate/lint_finding.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::annotate {

struct LintOptions {
  std::optional<formats::Format> format;  // detected when empty
  std::vector<std::string> class_names;   // the known classes; empty = no class list
  formats::VocOffset voc_offset = formats::VocOffset::kOneBased;
  int min_instances = 5;        // classes with fewer objects are reported (>= 0; 0 = off)
  double duplicate_iou = 0.95;  // same class and IoU >= this: duplicate objects, in (0, 1]
  bool decode_images = false;   // also decode every image in full (slow; finds corrupt pixel data)

  Status Validate() const;
};

struct LintResult {
  formats::Format format = formats::Format::kVoc;
  std::vector<Finding> findings;  // sorted by file and place
  int64_t samples = 0;
  int64_t objects = 0;
  int64_t errors = 0;
  int64_t warnings = 0;
  int64_t fixable = 0;
  bool Clean() const { return errors == 0; }
};

// Lints the dataset at `path`. Fails only when it cannot be read at all (no such path,
// unknown format, no label files); every problem inside it is a finding.
Result<LintResult> Lint(const std::filesystem::path& path, const LintOptions& options);

// The findings as text lines (one per finding, then a summary) and as figures
// ("findings": [...], "errors", "warnings", ...).
void DescribeLint(const LintResult& result, Report& report);

struct FixOptions {
  std::filesystem::path out;  // where the repaired dataset is written (same format)
  Overwrite overwrite = Overwrite::kNo;
  formats::ImageMode images = formats::ImageMode::kCopy;
};

struct FixResult {
  LintResult before;
  LintResult after;                  // lint of the written output: what no repair could remove
  std::vector<std::string> changes;  // "file:place: what was changed", one per repair
};

// Lints `path`, repairs every fixable finding (drops degenerate shapes and what the
// reader rejects, clips to the image, reorders DOTA vertices, normalises rotated boxes,
// removes repeated vertices and duplicate objects, rewrites files without BOM or
// declaration), writes the repaired dataset atomically to fix.out, and lints it again.
Result<FixResult> LintAndFix(const std::filesystem::path& path, const LintOptions& options, const FixOptions& fix,
                             Report& report);

}  // namespace graspkit::annotate
