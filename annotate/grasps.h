// SPDX-License-Identifier: MIT
// `graspkit grasps`: grasp labels derived by a rule (annotate/grasp_rules.h) for a dataset
// that has none, written in a format that can hold grasps.
#pragma once

#include <filesystem>
#include <optional>

#include "annotate/grasp_rules.h"
#include "core/files.h"
#include "core/shard.h"
#include "formats/format.h"

namespace graspkit::annotate {

struct GraspsOutput {
  std::filesystem::path out;
  // Output format; default: the input's. It must hold grasps (LabelMe shapes, COCO's
  // "grasps" extra field, Cornell rectangles, Jacquard lines); others are refused.
  std::optional<formats::Format> to;
  formats::ImageMode images = formats::ImageMode::kCopy;
  Overwrite overwrite = Overwrite::kNo;
  Shard shard;  // the samples to label (core/shard.h, keyed by image path); all by default
};

// Reads `path`, derives a grasp for every object (formats::Read options as given), and
// writes the dataset with its grasps to output.out atomically. Counts in `report` what
// was derived and what was not, and why.
Status DeriveGraspLabels(const std::filesystem::path& path, const formats::ReadOptions& read,
                         const GraspRuleOptions& rule, const GraspsOutput& output, Report& report);

}  // namespace graspkit::annotate
