// SPDX-License-Identifier: MIT
// Writing a dataset sample by sample, for callers that make the samples one at a time
// (augment), so that memory does not hold every sample's labels:
//
// - the formats with one label file per image (VOC, roLabelImg, LabelMe, DOTA, YOLO,
//   YOLO-seg, YOLO-OBB) write a sample's labels and place its image when it is added,
//   keeping only its name, split and classes for the split and class lists; webdataset
//   keeps a sample's labels and image path until the samples before it came, then
//   appends it to its shard (formats/webdataset.h);
// - the others (COCO, Cornell, Jacquard, box list) hold the samples and write them whole
//   at Finish.
//
// The output is Write()'s for the same samples, with one difference for the first kind:
// categories no sample uses are not known to be unused until the end, so VOC's
// class_names.txt (written when masks are) lists them too.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dataset.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/derive.h"
#include "formats/format.h"
#include "formats/registry.h"

namespace graspkit::formats {

class StreamWriter {
 public:
  // `header`: the root image paths are relative to, the categories and attributes (its
  // samples are ignored). `image_paths`: the image path of every sample that may be
  // added, by index; the output names come from them. `config` is recorded beside the
  // output (formats/io.h). Fails when `out` exists and options.overwrite is kNo.
  static Result<std::unique_ptr<StreamWriter>> Open(const Dataset& header, const std::vector<std::string>& image_paths,
                                                    const std::filesystem::path& out, const WriteOptions& options,
                                                    nlohmann::ordered_json config);
  ~StreamWriter();

  // Adds sample `index` of the image paths. Thread-safe for distinct indices; each index
  // at most once.
  Status Add(size_t index, Sample sample);

  // Writes the rest and commits the output: nothing appears at `out` before. Indices never
  // added are left out. Counts what was derived and written in `report`.
  Status Finish(Report& report);

  // Adds `key` to the configuration recorded beside the output; before Finish (a run's
  // counts, known only once every sample went through).
  void RecordInConfig(const std::string& key, nlohmann::ordered_json value) { config_[key] = std::move(value); }

  // Whether samples are written as they are added (the first kind above).
  bool streams() const { return sink_ != nullptr; }

 private:
  StreamWriter() = default;

  Dataset header_;  // prepared for the format when streaming
  std::filesystem::path out_;
  WriteOptions options_;
  nlohmann::ordered_json config_;
  Capabilities caps_;
  // Streaming.
  std::optional<AtomicOutput> output_;
  std::unique_ptr<SampleSink> sink_;
  std::vector<std::string> names_;
  std::mutex report_mutex_;
  Report report_;
  std::atomic<int64_t> samples_written_{0}, objects_written_{0};
  // Holding.
  std::vector<std::optional<Sample>> held_;
};

}  // namespace graspkit::formats
