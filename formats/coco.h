// SPDX-License-Identifier: MIT
// COCO instances JSON (ground truth) and COCO results JSON (detections).
//
// Instances file: {"images", "annotations", "categories", + any other top-level keys}.
// Read into a Dataset as follows; everything else is carried in `attributes` (top-level
// keys such as info/licenses in Dataset::attributes, image keys such as coco_url in
// Sample::attributes, category keys such as keypoints/skeleton in Category::attributes,
// annotation keys such as num_keypoints in Object::attributes) and written back.
// - images[i]: id -> Sample::source_id, file_name -> image_path (kept as written),
//   width/height (0 when absent). Samples keep the file's image order.
// - categories: ids kept as they are (sparse ids such as COCO's 1..90 stay sparse).
// - annotations: appended to their image's sample in file order.
//   * geometry: `segmentation` polygons -> Polygon (one ring per polygon, vertex order
//     kept); RLE, compressed string or uncompressed counts -> Mask (size [h, w] checked
//     against the image); no segmentation, or an empty list -> Box from `bbox`.
//   * Object::bbox = the file's `bbox` ([x, y, w, h] -> [x, x+w] x [y, y+h]) when the
//     geometry is not itself that box; Object::area = the file's `area`, carried, never
//     recomputed. So an object's box is `bbox ? *bbox : BoundingBox(geometry)`.
//   * iscrowd (0/1) -> Object::iscrowd; keypoints [x, y, v, ...] -> Object::keypoints;
//     score (detections kept in instances form, as Datumaro writes them) -> Object::score.
//   * `id` is kept in the hint Object::attributes["coco:id"] (an empty segmentation list
//     in "coco:empty_segmentation"); the writer reuses such ids when they are unique
//     integers and renumbers all annotations 1.. otherwise. Other formats ignore hints.
//   * graspkit flags COCO has no key for travel in the annotation's `attributes` object
//     (Datumaro/CVAT's convention): difficult, truncated, occluded, group_id, track_id.
// Frame: COCO's pixel frame is graspkit's (core/geometry.h); nothing is shifted.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/detections.h"
#include "formats/format.h"
#include "formats/registry.h"

namespace graspkit::formats {

// Reads a COCO instances JSON file. Dataset::root is the folder the images are in: for
// <d>/annotations/instances_<split>.json the first that exists of <d>/images/<split>,
// <d>/<split>, <d>/images, else <d>; for <d>/<name>.json, <d>/images or <d>.
// Sample::split is <split> for instances_<split> file names ("default" = none). Fails on the first malformed value with the file
// and its JSON path unless options.lenient (then the bad annotation is skipped and
// counted in `report`).
Result<Dataset> ReadCoco(const std::filesystem::path& json_file, const ReadOptions& options, Report& report);
// The same from JSON text in memory; `file` names errors, root is left empty.
Result<Dataset> ParseCoco(std::string_view json_text, const std::string& file, const ReadOptions& options,
                          Report& report);

struct CocoWriteOptions {
  CocoRle rle = CocoRle::kAsCoco;
  // Write `area` computed from the geometry instead of the carried Object::area (an
  // object without one always gets the computed area, counted).
  bool recompute_area = false;
};

// The COCO image id of every sample, in sample order: Sample::source_id when every sample
// has one and they are unique, 1..N otherwise. The writer and ReadCocoResults agree on it.
std::vector<int64_t> CocoImageIds(const Dataset& dataset);

// Writes `dataset` as one COCO instances JSON file at `json_file` (the caller stages it
// atomically). What COCO cannot hold is derived or dropped by PrepareForWrite
// (formats/derive.h) with CocoCapabilities(), and counted in `report`: rotated boxes,
// grasps and circles become polygons, polylines and point sets are dropped; the flags
// difficult/truncated/occluded and group/track ids go in the annotation's "attributes".
Status WriteCoco(const Dataset& dataset, const std::filesystem::path& json_file, const CocoWriteOptions& options,
                 Report& report);
// The same into a string.
Result<std::string> FormatCoco(const Dataset& dataset, const CocoWriteOptions& options, Report& report);
// The same for a dataset PrepareForWrite already brought down to CocoCapabilities().
std::string FormatPreparedCoco(const Dataset& dataset, const CocoWriteOptions& options, Report& report);

// Reads a COCO results (detections) file: a JSON list of {image_id, category_id, score,
// bbox and/or segmentation (RLE) and/or keypoints}, matched against `truth`:
// - image_id must be one of CocoImageIds(truth), category_id one of truth's categories;
// - the result has truth's categories and one sample per truth sample, in the same order
//   and with the same image_path/size/split/source_id, holding that image's detections in
//   file order (so detections of truth.samples[i] are result.samples[i].objects);
// - each detection: score -> Object::score; geometry = Box from bbox, or Mask from an RLE
//   segmentation (then Object::bbox carries the bbox when given), or the keypoints as a
//   PointSet when there is nothing else; keypoints -> Object::keypoints; extra keys such
//   as area are carried (area in Object::area).
// Fails with the file and JSON path of the first bad detection unless options.lenient.
Result<Dataset> ReadCocoResults(const std::filesystem::path& json_file, const Dataset& truth,
                                const ReadOptions& options, Report& report);
Result<Dataset> ParseCocoResults(std::string_view json_text, const std::string& file, const Dataset& truth,
                                 const ReadOptions& options, Report& report);
// The same detections as a compact table (formats/detections.h), for evaluating large
// files: the file is parsed in windows of about 64 KB (memory does not grow with it) and
// no Object is built. ReadCocoResults is this plus DetectionTable::ToDataset. With the
// keypoints of a detection that also has a segmentation the only thing dropped (counted).
Result<DetectionTable> ReadCocoDetections(const std::filesystem::path& json_file, const Dataset& truth,
                                          const ReadOptions& options, Report& report);
Result<DetectionTable> ParseCocoDetections(std::string_view json_text, const std::string& file,
                                           const Dataset& truth, const ReadOptions& options, Report& report);

// Writes the detections of `detections` (objects with a score; its samples and categories
// give image_id and category_id as for the instances writer) as a COCO results list: bbox
// for every detection, plus the segmentation of mask (compressed RLE) and polygon geometry
// and keypoints when present. Objects without a score are counted and left out.
Status WriteCocoResults(const Dataset& detections, const std::filesystem::path& json_file, Report& report);
Result<std::string> FormatCocoResults(const Dataset& detections, Report& report);
// One sample's records of that list, appended to `out` (comma-separated; `first` says
// whether a record came before), for writers that stream: "[" + records + "]\n" is the file.
void AppendCocoResults(const Sample& sample, int64_t image_id, std::string& out, bool& first, Report& report);

// Registry entry (formats/registry.h). Layout read and written:
//   <root>/annotations/instances_<split>.json  one file per split ("default" when none)
//   <root>/images/<split>/<file_name>          (Datumaro/CVAT's layout)
// COCO's own <root>/<split>/ image folders and a single JSON file with its images beside
// it (or in images/ beside it) are read too. Writing to a path ending in .json writes that
// one file and places no images. A file_name that is not a plain relative path is
// replaced by the image's file name.
int DetectCoco(const std::filesystem::path& path);
Result<Dataset> ReadCocoLayout(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteCocoLayout(const Dataset& dataset, const WriteTarget& target,
                                                    const WriteOptions& options, Report& report);
Capabilities CocoCapabilities();

}  // namespace graspkit::formats
