// SPDX-License-Identifier: MIT
// `graspkit draw`: every sample's objects drawn on its image (annotate/render.h), with
// detections against ground truth when given, one picture per image or contact sheets.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/dataset.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::annotate {

struct DrawOptions {
  // Detections to draw against the ground truth: a COCO results JSON (a list), or any
  // dataset format with scores; matched to the truth's images by file stem and to its
  // classes by name. Empty = ground truth only.
  std::filesystem::path detections;
  std::optional<formats::Format> detections_format;  // detected when empty
  std::vector<std::string> only_classes;  // draw only these classes; empty = all
  double iou = 0.5;         // a detection matches a truth of its class at IoU >= this, in (0, 1]
  double min_score = 0;     // detections scoring below are not drawn, in [0, 1]
  int sheet = 0;            // images per contact sheet (>= 0); 0 = one picture per image
  int tile_px = 320;        // contact sheet tile size, px (>= 32)
  std::string ext = ".png"; // ".png" or ".jpg"
  Overwrite overwrite = Overwrite::kNo;

  Status Validate() const;
};

// Draws one sample on `image` (BGR, modified): truth in solid lines, detections (when
// `detections` is given) dashed; matched detections labelled "class score", false
// positives "FP class score", truth without a detection "MISSED class". Colours come
// from the class's position in `truth`'s categories.
void DrawSample(cv::Mat& image, const Dataset& truth, const Sample& sample, const Sample* detections,
                const DrawOptions& options, Report& report);

// The detections of `options.detections` as one sample per sample of `truth` (empty where
// none): matched by image stem, classes by name (others are counted and dropped).
Result<std::vector<Sample>> ReadDetectionsFor(const Dataset& truth, const DrawOptions& options, Report& report);

// The image of a sample (its file, or the image embedded in the labels), turned as its
// labels expect. A missing image gives a dark canvas of the label's size and `missing`.
cv::Mat LoadSampleImage(const Dataset& dataset, const Sample& sample, bool& missing);

// Reads the dataset at `path` (and the detections), draws every sample, and writes the
// pictures into the folder `out` atomically: <stem><ext> per image, or sheet_0001<ext>,
// ... with `sheet` images each. Missing images are drawn on a blank canvas of the label's
// size (counted).
Status Draw(const std::filesystem::path& path, const formats::ReadOptions& read, const DrawOptions& options,
            const std::filesystem::path& out, Report& report);

}  // namespace graspkit::annotate
