// SPDX-License-Identifier: MIT
// graspkit track: read detections, number them per sequence, write the tracks, report
// (and score them when truth is given).
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/format.h"
#include "motion/mot_metrics.h"
#include "motion/tracker.h"

namespace graspkit::motion {

struct TrackRunOptions {
  std::filesystem::path detections;  // anything ReadTracks reads (motion/track_io.h)
  std::filesystem::path frames;      // with COCO results as detections: the dataset whose images are the frames
  std::filesystem::path out;
  std::string to = "mot";            // mot, or a graspkit format name
  formats::ReadOptions read;
  TrackerOptions tracker;
  std::filesystem::path truth;       // optional: score the tracks (eval --metric mot)
  std::filesystem::path draw;        // optional: pictures of the tracks (motion/track_draw.h), a folder per sequence
  Overwrite overwrite = Overwrite::kNo;
};

Status RunTrack(const TrackRunOptions& options, Report& report);

}  // namespace graspkit::motion
