// SPDX-License-Identifier: MIT
// Reading a dataset sample by sample, for callers that handle each sample once in a
// bounded pipeline (augment), so that memory does not hold every sample's labels:
//
// - VOC and roLabelImg trees, LabelMe, DOTA and YOLO folders and webdataset shards (each
//   sample's JSON; its image read from the tar when taken) are scanned once when opened (each file parsed, its image
//   path and classes kept: categories are settled in file order, as Read() settles them,
//   and bad files are skipped or fail there), then each file is parsed again when its
//   sample is taken;
// - the other formats are read whole when opened and their samples handed out.
//
// Either way the samples are Read()'s, in Read()'s order.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::formats {

class SampleSource {
 public:
  // Detects the format when options.format is empty. Counts what Read() counts.
  static Result<std::unique_ptr<SampleSource>> Open(const std::filesystem::path& path, const ReadOptions& options,
                                                    Report& report);
  virtual ~SampleSource() = default;

  Format format() const { return format_; }
  // The root, categories and attributes; no samples.
  const Dataset& header() const { return header_; }
  // The image path of every sample, in order.
  const std::vector<std::string>& image_paths() const { return image_paths_; }
  size_t size() const { return image_paths_.size(); }

  // Sample `index`, once (it is not kept). Thread-safe for distinct indices.
  virtual Result<Sample> Take(size_t index) = 0;
  // Whether samples are parsed when taken (the first kind above).
  virtual bool streams() const = 0;

 protected:
  Format format_ = Format::kCoco;
  Dataset header_;
  std::vector<std::string> image_paths_;
};

// For readers: a source handing out the samples of a dataset read whole.
std::unique_ptr<SampleSource> MakeWholeSource(Format format, Dataset dataset);

// For readers: a source whose samples are parsed again when taken. `header` holds the
// root and the categories the scan settled; `reread(i)` gives sample i as the scan read
// it (from worker threads, each i once).
std::unique_ptr<SampleSource> MakeRereadSource(Format format, Dataset header, std::vector<std::string> image_paths,
                                               std::function<Result<Sample>(size_t index)> reread);

}  // namespace graspkit::formats
