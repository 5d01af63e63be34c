// SPDX-License-Identifier: MIT
// What `lint` reads a dataset into: the dataset as the formats' readers see it in
// lenient mode, plus where every sample and object came from (label file, place in it),
// plus what the readers rejected and the byte-level traps a reader passes over. Each
// annotation file is read once and parsed once, by the formats library's own parser for
// that file; nothing here parses a format a second time.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "annotate/image_header.h"
#include "annotate/lint_finding.h"
#include "core/dataset.h"
#include "core/error.h"
#include "formats/format.h"

namespace graspkit::annotate {

struct LintSource {
  formats::Format format = formats::Format::kVoc;
  std::filesystem::path path;  // what the user named
  Dataset dataset;             // lenient read, categories from the labels (no class list)
  std::vector<std::string> label_file;                 // per sample: its label file, as reported
  std::vector<std::string> image_where;                // per sample: where the label names its image
  std::vector<std::vector<std::string>> object_where;  // per sample, per object: its place
  std::vector<Finding> findings;  // records the reader rejected, byte-level traps, split lists
  // Per sample, the image header when the reading pass already read it (VOC: in the same
  // parallel pass as the labels); empty = read it in annotate/lint_images.h.
  std::vector<std::optional<Result<ImageHeader>>> image_headers;
  bool places_exact = true;       // false when a format gives objects only by index
};

// Reads `path` in `format` for linting. Fails only when nothing can be read (no such
// folder, no label files); every bad file or record becomes a finding instead.
Result<LintSource> ReadForLint(const std::filesystem::path& path, formats::Format format, formats::VocOffset offset);

// A path as findings report it: relative to `root` when inside it, else as given.
std::string ReportedPath(const std::filesystem::path& file, const std::filesystem::path& root);

// A finding (severity error) for what a reader rejected: its message and place, with a
// code naming the kind of problem when the message says it ("not-finite",
// "degenerate-shape", "too-few-points"), "rejected-record" otherwise.
Finding RejectedByReader(const Error& error, const std::filesystem::path& root);

}  // namespace graspkit::annotate
