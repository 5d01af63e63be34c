// SPDX-License-Identifier: MIT
// The table formats::Detect/Read/Write dispatch through: one row per format, naming its
// detector, reader, writer and what it can hold. Adding a format = its own file pair
// plus one row in registry.cc.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/derive.h"
#include "formats/format.h"

namespace graspkit::formats {

// Where a writer writes: `staging` is a not-yet-existing path that becomes `target` when
// the whole output is complete. A folder format creates `staging` as a folder; a
// single-file format writes the file `staging`. `target` is only for computing
// relative paths that must be valid after the move; never write there.
struct WriteTarget {
  std::filesystem::path staging;
  std::filesystem::path target;
};

// One image the writer wants placed in its output: sample `sample` of the dataset goes to
// `dest` (relative to the staging folder). io.cc copies, links or writes the embedded
// bytes according to WriteOptions::images, after the writer returns.
struct ImagePlacement {
  size_t sample = 0;
  std::filesystem::path dest;
};

// How sure a detector is that a path holds its format: 0 = not this format; formats
// that share a container (roLabelImg and VOC XML) score the more specific one higher.
using DetectFn = int (*)(const std::filesystem::path& path);
using ReadFn = Result<Dataset> (*)(const std::filesystem::path& path, const ReadOptions& options, Report& report);
// Receives a dataset already reduced by PrepareForWrite to what `capabilities` holds.
using WriteFn = Result<std::vector<ImagePlacement>> (*)(const Dataset& dataset, const WriteTarget& target,
                                                         const WriteOptions& options, Report& report);

// The format's writer one sample at a time (formats/sample_sink.h), for the formats with
// one label file per image; `header` is the dataset (its samples, when present, are all
// that will be added).
class SampleSink;
using OpenSinkFn = Result<std::unique_ptr<SampleSink>> (*)(const Dataset& header, size_t count,
                                                           const WriteTarget& target, const WriteOptions& options);

// The format's reader one sample at a time (formats/sample_source.h).
class SampleSource;
using OpenSourceFn = Result<std::unique_ptr<SampleSource>> (*)(const std::filesystem::path& path,
                                                               const ReadOptions& options, Report& report);

// The output name (no extension) of every sample, from its image path, for the formats
// whose names follow their own rule; `out` names the output in errors.
using NamesFn = Result<std::vector<std::string>> (*)(const std::vector<std::string>& image_paths, bool six_digit,
                                                     const std::filesystem::path& out);

struct FormatEntry {
  Format format;
  DetectFn detect;
  ReadFn read;
  WriteFn write;
  Capabilities (*capabilities)();
  OpenSinkFn open_sink = nullptr;  // nullptr: the format is written whole (one file, or names that need all samples)
  OpenSourceFn open_source = nullptr;  // nullptr: the format is read whole
  NamesFn names = nullptr;  // nullptr: OutputNames (formats/write_support.h)
};

// The entry of `format`, or nullptr when this build has no reader/writer for it.
const FormatEntry* FindFormat(Format format);
const std::vector<FormatEntry>& RegisteredFormats();
// FindFormat, failing with "this build cannot <action> format ..." when absent.
Result<const FormatEntry*> EntryFor(Format format, const char* action);
// The entry that reads `path`: options.format, else the detected format (io.cc). Fails
// when the path does not exist or the format cannot be told.
Result<const FormatEntry*> ReaderFor(const std::filesystem::path& path, const ReadOptions& options);

}  // namespace graspkit::formats
