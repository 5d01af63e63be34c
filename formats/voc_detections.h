// SPDX-License-Identifier: MIT
// Pascal VOC per-class detection files, as py-faster-rcnn's voc_eval.py and the VOC devkit
// read them: one file per class (comp4_det_test_<class>.txt, det_<class>.txt or
// <class>.txt), one detection per line:
//   <image id> <score> <xmin> <ymin> <xmax> <ymax>
// The image id is the stem of the image's file name; coordinates are VOC pixel integers
// (or decimals), shifted into graspkit's frame like the VOC reader's boxes
// (ReadOptions::voc_offset: by default [xmin - 1, xmax]), so that IoU in the pixel frame
// equals the devkit's "+1" IoU.
#pragma once

#include <filesystem>

#include "formats/detections.h"
#include "formats/format.h"

namespace graspkit::formats {

// The class a detection file is for: the longest category name of `truth` that the file
// stem equals or ends with after a '_' ("comp4_det_test_pottedplant" -> "pottedplant");
// nullptr when none.
const Category* VocDetectionClass(const std::filesystem::path& file, const Dataset& truth);

// True when `path` is one such file, or a folder whose .txt files all name classes of
// `truth` and none names one of its images (a YOLO label folder names images).
bool LooksLikeVocDetections(const std::filesystem::path& path, const Dataset& truth);

// Reads the detections of `path` (a file or a folder of such files), files in name order,
// lines in file order. A line without six fields, a coordinate or score that is not a
// finite number, an image id that is not a stem of `truth`, or a box with xmax < xmin or
// ymax < ymin fails with the file and line (options.lenient: skipped and counted).
// Scores are checked by the evaluator.
Result<DetectionTable> ReadVocDetections(const std::filesystem::path& path, const Dataset& truth,
                                         const ReadOptions& options, Report& report);

// Writes the scored objects of `detections` as comp4_det_test_<class>.txt files in
// `folder` (one per class that has detections; lines in sample order), coordinates
// shifted back as ReadVocDetections shifts them in (VocOffset::kOneBased: xmin = x0 + 1,
// xmax = x1), numbers in their shortest exact form. The image id is each image's stem.
// Fails on a class name that cannot name a file (blank, '/', whitespace) or two images
// of the same stem; objects without a score are counted and left out.
Status WriteVocDetections(const Dataset& detections, const std::filesystem::path& folder, VocOffset offset,
                          Report& report);

}  // namespace graspkit::formats
