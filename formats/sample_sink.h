// SPDX-License-Identifier: MIT
// The writers of the formats that hold one label file per image (VOC, roLabelImg,
// LabelMe, DOTA, YOLO), one sample at a time: Add writes a sample's own files the moment
// it is given; Finish writes the files about the whole dataset (split lists, class lists)
// from the little Add kept of each sample (its name, split, classes). Write() of a whole
// dataset and the streaming writer (formats/stream_writer.h) both go through them, so a
// streamed output is the same as a written one. Private to formats/.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/registry.h"

namespace graspkit::formats {

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Writes the files of sample `index` (< the count given at opening) under the staging
  // folder, named `name` (OutputNames). Thread-safe for distinct indices; each index at
  // most once. Returns where the sample's image goes, relative to the staging folder, or
  // nullopt when it has none to place.
  virtual Result<std::optional<std::filesystem::path>> Add(size_t index, const Sample& sample, const std::string& name,
                                                           Report& report) = 0;
  // Writes the files about the whole dataset from the samples added (indices never added
  // are left out). Called once, after every Add returned.
  virtual Status Finish(Report& report) = 0;
};

// The dataset without its samples: what a sink keeps of its header.
Dataset HeaderOf(const Dataset& dataset);

// A WriteFn (formats/registry.h) made of a sink: names every sample (with `names`, else
// OutputNames), adds them in parallel, merges their reports in order, then finishes.
Result<std::vector<ImagePlacement>> WriteThroughSink(OpenSinkFn open, const Dataset& dataset,
                                                     const WriteTarget& target, const WriteOptions& options,
                                                     Report& report, NamesFn names = nullptr);

}  // namespace graspkit::formats
