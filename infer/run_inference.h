// SPDX-License-Identifier: MIT
// `graspkit infer`: a network run over a dataset's images, in the dataset's order, into
// scored detections that line up with its truth; written as detection files or as labels
// of any dataset format; per-image, per-stage timings.
//
// Post-processing is each family's reference: confidence = the best class score (YOLOv5:
// objectness x class), kept when > conf; at most 30000 candidates; class-wise NMS
// (torchvision's, IoU > iou suppresses; OBB: Ultralytics' probiou Fast NMS); at most
// max_det; boxes mapped back to the photo and clipped to it (Ultralytics scale_boxes);
// OBB boxes regularised as Ultralytics does, then in graspkit's le90 convention; masks
// as infer/mask_assembly.h says, run-length encoded at the photo's size.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "core/shard.h"
#include "formats/format.h"
#include "infer/latency_eval.h"
#include "infer/model.h"

namespace graspkit::infer {

struct InferOptions {
  ModelOptions model;
  std::filesystem::path images;            // a dataset (any format formats::Read knows), an image folder or a .txt list
  std::optional<formats::Format> images_format;  // detected when empty
  std::vector<std::string> dataset_classes;       // class list for sources with class indices (YOLO)
  // Post-processing; unset = the family's default (Ultralytics predict: 0.25, 0.7, 300;
  // YOLACT's eval: 0.05, 0.5, 100). conf and iou in [0, 1], max_det >= 1.
  std::optional<float> conf;  // kept when confidence > conf
  std::optional<float> iou;   // NMS threshold (YOLOv5's detect.py uses 0.45)
  std::optional<int> max_det; // per image
  bool agnostic = false;  // NMS across classes
  int threads = 0;      // images decoded and post-processed at once, >= 0; 0 = one per core
  // Forward passes at once, >= 0, each on threads / streams of OpenCV's threads; 0 = one
  // per thread, at most 4 (the fastest split measured here: bench/infer/RESULTS_engine.md).
  int streams = 0;
  bool lenient = false; // an image that fails to decode is skipped and counted
  bool progress = false;  // a progress bar on stderr

  Status Validate() const;
};

// The images to run on: the dataset at `path`, or a folder of images (jpg, jpeg, png,
// bmp, tif, tiff, webp; sorted by name), or a text file listing image paths (relative to
// its folder). Fails naming the path when it is none of these or holds no image. The
// samples carry no labels (a dataset's are dropped once read).
Result<Dataset> ReadImageSource(const InferOptions& options, Report& report);

struct InferRun {
  Dataset detections;               // shaped like the source: its root, categories, samples
  std::vector<TimingRow> timings;   // per image: read, preprocess, forward, postprocess
  double wall_s = 0;
  double forward_s = 0;             // sum of the forward passes
  int streams = 1;                  // forward passes that ran at once
};

// Called once per image, in image order, from one thread, with the image's detections;
// when given, RunInference does not keep the objects, so memory stays flat.
using DetectionStream = std::function<Status(size_t index, const Sample& detections)>;

// Runs `model` over `source`'s images. Categories: the source's, matched to the model's
// class names by name; names it lacks are added. Detections whose box, clipped to the
// photo, has no area are dropped and counted (they can match nothing).
Result<InferRun> RunInference(const InferOptions& options, Model& model, const Dataset& source, Report& report,
                              const DetectionStream& stream = {});

// The images of `source` that `shard` holds (core/shard.h; keyed by image path), in source
// order, each carrying the COCO image id it has in the whole source (so that a shard's
// coco-results name images as one run's do); `items` receives [position in source, key]
// of each, for the shard record.
Dataset ShardOfSource(const Dataset& source, const Shard& shard, std::vector<std::pair<size_t, std::string>>& items);

// What a run was asked to do, for the configuration file of a sharded run's output (its
// RunHash tells the runs of shards apart): the model, the images, the output kind and the
// post-processing given.
nlohmann::ordered_json InferConfiguration(const InferOptions& options, const std::string& to);

// The per-stage latency table and the throughput figures in `report`.
void ReportInferRun(const InferRun& run, const Model& model, Report& report);

}  // namespace graspkit::infer
