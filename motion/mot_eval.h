// SPDX-License-Identifier: MIT
// graspkit eval --metric mot: the tracking metrics (motion/mot_metrics.h) of result
// files against truth, per sequence and combined, as a Report.
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/report.h"
#include "formats/format.h"
#include "motion/mot_metrics.h"
#include "motion/track_io.h"

namespace graspkit::motion {

struct MotEvalOptions {
  std::filesystem::path truth;    // anything ReadTracks reads as truth
  std::filesystem::path results;  // anything ReadTracks reads, with ids
  formats::ReadOptions read;      // for graspkit-format inputs
  MotOptions metrics;
};

// Pairs sequences by name (one against one pairs whatever the names); fails on a truth
// sequence without results, or results for an unknown sequence. MOTChallenge rows without
// an id (-1) fail too: they are detections, not tracks; a dataset's objects without a
// track_id are left out (counted): a tracker left them unnumbered.
Status EvaluateMot(const MotEvalOptions& options, Report& report);

// Each truth sequence scored against the results sequence of the same name (one against
// one pairs whatever the names). Fails naming `results_path` on a truth sequence without
// results or a results row without an id, and (kRefuse) on results for a sequence the
// truth does not have; kIgnore leaves those unscored.
enum class ExtraResults { kRefuse, kIgnore };
Result<std::vector<MotFigures>> ScoreSequences(const std::vector<TrackSequence>& truth,
                                               const std::vector<TrackSequence>& results, const MotOptions& options,
                                               ExtraResults extra, const std::string& results_path);

// The figures of `figures` as Report text (one table row per sequence and COMBINED) and
// JSON ({"sequences": [...], "combined": {...}}).
void ReportTracking(const std::vector<MotFigures>& sequences, const MotFigures& combined, Report& report);

}  // namespace graspkit::motion
