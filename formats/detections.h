// SPDX-License-Identifier: MIT
// Scored detections of many images as one compact table: what the detection-file readers
// (COCO results, DOTA Task1) give the evaluator. A Dataset holds the same detections as
// objects, but an Object is ~300 bytes; half a million of them cost more to allocate than
// to parse, so large result files are read into this table and turned into a Dataset only
// when a caller needs one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/geometry.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::formats {

struct DetectionTable {
  // One entry per detection, in file order.
  std::vector<uint32_t> sample;   // index into the ground truth's samples
  std::vector<int> category_id;   // a ground-truth category id
  std::vector<double> score;
  std::vector<Box> box;           // the file's box, or the enclosing box of `shape`
  // Empty while every detection is a plain box; otherwise one per detection: the Mask
  // (COCO segmentation results), Polygon (DOTA quadrilaterals in their vertex order, COCO
  // polygon results), PointSet (COCO keypoint results), or the Box itself.
  std::vector<Geometry> shape;
  // What few detections carry besides (COCO extra keys, "area", "keypoint_scores"):
  // (detection index, attributes), in index order.
  std::vector<std::pair<uint32_t, Attributes>> extras;
  // Whether the file's first detection carried a box: pycocotools' loadRes then takes
  // every detection's area as bbox[2] * bbox[3], even for segmentations (COCO results).
  bool first_has_bbox = false;

  size_t size() const { return score.size(); }
  void Reserve(size_t n);
  // Appends a detection whose geometry is its box.
  void Add(uint32_t sample_index, int category, double detection_score, const Box& detection_box);
  // Appends a detection with a shape (filling `shape` with the boxes before it if needed).
  void Add(uint32_t sample_index, int category, double detection_score, const Box& detection_box, Geometry geometry);

  // The detections as a Dataset shaped like `truth`: its root and categories, one sample per
  // truth sample (same image path, size, split and source id; no truth objects), holding
  // its detections in file order. Object: score, geometry = the shape (bbox = box) or the
  // box, keypoints = a PointSet shape, area and other extras from `extras`.
  Dataset ToDataset(const Dataset& truth) const;
};

// Sample indices of `truth` by image id (the stem of the image's file name), as the
// per-class detection files name images; -1 for a stem two samples share.
std::unordered_map<std::string, int64_t> SampleIndexByStem(const Dataset& truth);

// Reads per-class detection files (DOTA Task1, VOC) into one table, in the given order:
// `read_file` reads one file's lines; a failing file stops the read unless
// options.lenient, which skips and notes it.
using DetectionFileReader = Status (*)(const std::filesystem::path& file, const Dataset& truth,
                                       const std::unordered_map<std::string, int64_t>& by_stem,
                                       const ReadOptions& options, DetectionTable& table, Report& report);
Result<DetectionTable> ReadDetectionFiles(const std::vector<std::filesystem::path>& files, const Dataset& truth,
                                          const ReadOptions& options, Report& report, DetectionFileReader read_file);

// Calls `visit(tokens, image, score, where)` for every line of a per-class detection file:
// `fields` blank-separated fields, an image id (a truth stem), a finite score, then the
// geometry the caller parses (`what` names it in the field-count error). A bad line fails
// with the file and line; with options.lenient it is skipped and noted.
using DetectionLineVisitor = std::function<Status(const std::vector<std::string_view>& tokens, uint32_t image,
                                                  double score, const std::string& where)>;
Status ForEachDetectionLine(const std::filesystem::path& file, size_t fields, const std::string& what,
                            const std::unordered_map<std::string, int64_t>& by_stem, const ReadOptions& options,
                            Report& report, const DetectionLineVisitor& visit);

}  // namespace graspkit::formats
