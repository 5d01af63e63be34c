// SPDX-License-Identifier: MIT
// `graspkit report eval`: the page of one evaluation. Its numbers are the figures `eval`
// printed (the same call made them; the page only lays them out); its pictures are the
// images with the most misses and false positives, truth beside detections, matched as
// `graspkit draw --det` matches them (annotate/detection_match.h: one image at a time,
// greedy by score), which is not the evaluator's matching and is said so on the page.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/report.h"
#include "formats/format.h"
#include "infer/evaluate.h"
#include "report/page_options.h"

namespace graspkit::report {

struct EvalPageInputs {
  std::string metric;              // as eval --metric names it
  const Report* evaluation = nullptr;  // what eval printed: its figures and its table
  const infer::EvalPlots* plots = nullptr;  // the drawings of --plots (may be empty)
  // For the pictures and the score distribution (detection metrics): the truth and the
  // detections as eval read them. Empty detections: no pictures.
  std::filesystem::path truth, detections;
  formats::ReadOptions truth_read;
  std::optional<formats::Format> detections_format;
  double iou = 0.5;        // a detection matches a truth of its class at IoU >= this, in (0, 1]
  double min_score = 0.25; // detections drawn and counted in the ranking score at least this, in [0, 1]
};

// Lays out the page and writes it to page.out; `report` gets the page's own counts
// (pictures drawn, images missing).
Status WriteEvalPage(const EvalPageInputs& in, const PageOptions& page, Report& report);

}  // namespace graspkit::report
