// SPDX-License-Identifier: MIT
// Where `graspkit infer` puts its detections: `--to` coco-results (default; written image
// by image as the run goes, so memory stays flat), dota-task1, voc-det (VOC per-class
// comp4_det_test_<class>.txt files, 1-based like VOC XML), or a dataset format name
// (coco, labelme, voc, rolabelimg, dota, yolo, yolo-seg, yolo-obb: labels with scores where
// the format holds them, for model-assisted labelling), and the timing log. Every output
// is staged beside its target and renamed into place only when all are complete.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/dataset.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "infer/run_inference.h"

namespace graspkit::infer {

struct DetectionOutput {
  std::string to = "coco-results";
  std::filesystem::path out;
  Overwrite overwrite = Overwrite::kNo;
  std::filesystem::path timings;  // CSV image,stage,milliseconds,class (eval --metric latency reads it); empty: none
  // Not null: recorded as ConfigPathFor(out) beside the output, whatever its kind, and
  // replaced with it (a sharded run's configuration carries its shard record).
  nlohmann::ordered_json config;
};
// Fails on an unknown kind, or an output that exists without Overwrite::kYes.
Status ValidateOutput(const DetectionOutput& output);

class DetectionWriter {
 public:
  // `images` is the source the run goes over (its samples give the COCO image ids).
  static Result<std::unique_ptr<DetectionWriter>> Open(const DetectionOutput& output, const Dataset& images);
  ~DetectionWriter();
  DetectionWriter(const DetectionWriter&) = delete;
  DetectionWriter& operator=(const DetectionWriter&) = delete;

  // For RunInference when the kind streams (coco-results); empty otherwise.
  DetectionStream Stream(Report& report);
  // Writes what did not stream (from run.detections: everything when Stream() was not
  // used) and the timing log, then renames every output into place.
  Status Finish(const InferRun& run, Report& report);

 private:
  DetectionWriter() = default;
  DetectionOutput output_;
  std::vector<int64_t> image_ids_;
  std::optional<AtomicOutput> streamed_;
  std::FILE* file_ = nullptr;
  bool first_ = true;
  bool streaming_ = false;  // Stream() was handed out: the run's detections came through it
  std::string buffer_;
  std::optional<Error> failure_;
};

}  // namespace graspkit::infer
