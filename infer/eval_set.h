// SPDX-License-Identifier: MIT
// Ground truth and detections brought onto shared image and class indices, the common
// input of every detection metric. Images are matched by COCO image id when both sides
// carry one, else by file stem; classes by name (by id when the detections carry no class
// list, as COCO results do).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/detections.h"

namespace graspkit::infer {

struct EvalObject {
  const Object* object = nullptr;      // null for detections read into a DetectionTable
  const Geometry* geometry = nullptr;  // null for a table detection that is just its box
  Box box;           // the stored box (COCO bbox) or the geometry's enclosing box
  int image = 0;     // index into EvalSet::images
  int category = 0;  // index into EvalSet::classes
  int index = 0;     // position among the objects of its image (file order)
  double score = 1;  // detections only
  int input = 0;     // detections: position in the detections' input (file order over all images)
};

struct EvalSet {
  std::vector<const Sample*> images;  // ground-truth samples, in evaluation order
  std::vector<std::string> classes;   // class names, in evaluation order
  std::vector<int> class_ids;         // their ground-truth category ids
  std::vector<EvalObject> truths;     // sorted by (image, file order)
  std::vector<EvalObject> detections; // sorted by (image, file order)
  // Area-range area of the detections: their box's (pycocotools' loadRes when the first
  // result has a bbox, segmentations included), else their geometry's.
  bool detection_area_from_box = false;
};

// The geometry of `o`: *o.geometry, or o.box held in `scratch`.
inline const Geometry& GeometryOf(const EvalObject& o, Geometry& scratch) {
  if (o.geometry) return *o.geometry;
  scratch = o.box;
  return scratch;
}

struct EvalSetOptions {
  std::string detections_path;  // named in messages
  bool lenient = false;         // skip bad detections (counted) instead of failing
  // Grasp metric: detections of any class count (as class 0), and a detection without a
  // score gets this one (predicted-grasp files such as Jacquard's carry none).
  bool class_agnostic = false;
  std::optional<double> unscored;
  // Any finite score, not only [0, 1] (pycocotools only sorts them: graspkit.COCOeval).
  bool any_finite_score = false;
  // kPycocotools: a detection's area-range area is its box's when the first detection has
  // a box (loadRes' rule); kShape: its mask's or polygon's own area (a deliberate deviation).
  enum class DetectionArea { kPycocotools, kShape } detection_area = DetectionArea::kPycocotools;
};

// Image order: by COCO image id when every ground-truth sample has one (COCOeval's
// sorted imgIds), else ground-truth order. Class order: by ground-truth category id.
// Fails (or, lenient, skips and counts) on detections for images or classes the ground
// truth does not have, scores that are missing, NaN or outside [0, 1], and geometry
// with NaN, negative sizes or polygons of fewer than 3 points.
Result<EvalSet> BuildEvalSet(const Dataset& truth, const Dataset& detections,
                             const EvalSetOptions& options, Report& report);

// The same from a DetectionTable read against `truth` (its sample indices and category ids
// are the truth's), without building an Object per detection.
Result<EvalSet> BuildEvalSet(const Dataset& truth, const formats::DetectionTable& detections,
                             const EvalSetOptions& options, Report& report);

// offsets[i] .. offsets[i + 1] is the range of image i in `objects` (sorted by image).
std::vector<int> ImageOffsets(const std::vector<EvalObject>& objects, size_t images);

// The check BuildEvalSet applies to each detection's geometry; empty when it is sound.
std::string GeometryProblem(const Geometry& geometry);

}  // namespace graspkit::infer
