// SPDX-License-Identifier: MIT
// Reading and writing every on-disk format graspkit knows, into and from core::Dataset.
// Each format lives in its own file pair (formats/voc.h, formats/coco.h, ...); this is the
// one entry point commands use: it detects layouts, stages outputs atomically and copies
// images.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"

namespace graspkit::formats {

enum class Format {
  kVoc,         // Pascal VOC XML: Annotations/*.xml, JPEGImages/, ImageSets/Main/
  kRoLabelImg,  // roLabelImg XML: VOC plus <type>robndbox</type> rotated boxes
  kLabelMe,     // wkentaro/labelme JSON, one file per image
  kDota,        // DOTA labelTxt/*.txt quadrilaterals + images/
  kCoco,        // COCO instances JSON (+ images folder)
  kYolo,        // Ultralytics/Darknet detection txt, normalised cx cy w h
  kYoloSeg,     // Ultralytics segmentation txt, normalised polygons
  kYoloObb,     // Ultralytics OBB txt, 4 normalised corners
  kCornell,     // Cornell grasp rectangles pcd*cpos.txt / cneg.txt
  kJacquard,    // Jacquard grasps *_grasps.txt, x;y;theta;opening;jaw
  kBoxList,     // one line per image: "img.jpg cls x1 y1 x2 y2 cls ..."
  kWebDataset,  // webdataset tar shards: <key>.<image ext>, <key>.json, <key>.cls (formats/webdataset.h)
};

// The names used on the command line: voc, rolabelimg, labelme, dota, coco, yolo,
// yolo-seg, yolo-obb, cornell, jacquard, boxlist, webdataset.
const char* FormatName(Format format);
Result<Format> ParseFormat(const std::string& name);
std::vector<Format> AllFormats();

// How VOC integers map to the pixel frame. kOneBased (default, the VOC devkit's
// convention): a box over pixels xmin..xmax spans [xmin - 1, xmax]. kZeroBased: the
// integers are continuous coordinates as they stand (labelme2voc, Datumaro).
enum class VocOffset { kOneBased, kZeroBased };

struct ReadOptions {
  std::optional<Format> format;          // detected from the path when empty
  std::vector<std::string> class_names;  // class list (index order) for formats with class indices
  VocOffset voc_offset = VocOffset::kOneBased;
  bool lenient = false;  // skip bad records (counted in the report) instead of failing
};

// kMove renames the source images into the output (copying across file systems): for
// callers whose sources are their own temporary files (augment, composite); not a
// --images choice.
enum class ImageMode { kCopy, kLink, kNone, kMove };

// How COCO masks' run lengths are written.
enum class CocoRle {
  kAsCoco,         // crowd regions uncompressed (as COCO's own ground truth), others compressed
  kCompressed,     // pycocotools' compressed string everywhere
  kUncompressed,   // integer lists everywhere
};

struct WriteOptions {
  Format format = Format::kCoco;
  ImageMode images = ImageMode::kCopy;  // what happens to the image files
  Overwrite overwrite = Overwrite::kNo;
  VocOffset voc_offset = VocOffset::kOneBased;
  bool embed_image_data = false;  // LabelMe: write imageData
  bool six_digit_names = false;   // VOC: rename images 000001.jpg, ...
  bool recompute_area = false;    // COCO: write the area of the geometry, not the carried one
  CocoRle coco_rle = CocoRle::kAsCoco;  // COCO: how masks are written
  // webdataset: a shard is closed before the sample that would take it past either limit
  // (a sample larger than tar_bytes gets a shard of its own); 0 = no limit.
  uint64_t tar_bytes = 1'000'000'000;  // bytes per shard, headers and padding included
  uint64_t tar_samples = 0;            // samples per shard
};

// Detects the format of a file or folder from its layout and contents.
Result<Format> Detect(const std::filesystem::path& path);

// Reads a dataset. Bad input fails with the file and place unless options.lenient, in
// which case bad records are skipped and counted in `report`.
Result<Dataset> Read(const std::filesystem::path& path, const ReadOptions& options, Report& report);

// Writes `dataset` to `out` (a folder, or a file for single-file formats) atomically:
// nothing appears at `out` unless everything was written. Counts in `report` what the
// format could not hold and what was derived.
Status Write(const Dataset& dataset, const std::filesystem::path& out, const WriteOptions& options,
             Report& report);

}  // namespace graspkit::formats
