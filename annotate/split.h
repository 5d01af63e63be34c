// SPDX-License-Identifier: MIT
// `graspkit split`: plans a split (annotate/split_plan.h) and writes it the way each
// format expects.
//
// In place (no output folder): only split files are added beside the dataset, nothing
// else is touched:
//   - VOC / roLabelImg folders: ImageSets/Main/<split>.txt (one image id per line) and
//     <class>_<split>.txt ("<id> <flag>", 1 = has the class, 0 = only difficult ones,
//     -1 = none), plus trainval.txt when the splits include train and val. Ids are the
//     image file stems, as the VOC writer names files.
//   - COCO: one instances JSON per split beside the input, instances_<split>.json (what
//     the COCO reader takes the split from), images left where they are.
//   - any other format: splits/<split>.txt, one image path per line, relative to the
//     dataset root (Ultralytics' data.yaml accepts such lists).
// To an output folder: the whole dataset is written through formats::Write with every
// sample's split set (VOC: ImageSets/Main; YOLO: images/labels folders per split and
// data.yaml; LabelMe: the "split" key); single-file formats (COCO) get one file per split
// in the folder, instances_<split>.json.
#pragma once

#include <filesystem>
#include <optional>

#include "annotate/split_plan.h"
#include "core/files.h"
#include "formats/format.h"

namespace graspkit::annotate {

struct SplitOutput {
  std::filesystem::path out;           // empty = in place
  std::optional<formats::Format> to;   // output format with `out`; default: the input's
  formats::ImageMode images = formats::ImageMode::kCopy;
  Overwrite overwrite = Overwrite::kNo;  // replace existing split files or output
};

// Reads `path`, plans the split, writes it, and describes it in `report` (per-split and
// per-class counts, files written). Fails on bad input (unless read.lenient), invalid
// options, or an existing output without Overwrite::kYes; nothing is written then.
Result<SplitPlan> Split(const std::filesystem::path& path, const formats::ReadOptions& read, const SplitOptions& options,
                        const SplitOutput& output, Report& report);

// The samples of `dataset` in split `index` of `plan`, categories and attributes kept.
Dataset SplitSubset(const Dataset& dataset, const SplitPlan& plan, int index);

}  // namespace graspkit::annotate
