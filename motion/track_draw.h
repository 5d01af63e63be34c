// SPDX-License-Identifier: MIT
// Pictures of tracks: each frame's image with every track's box, its id and the path its
// centre took over the last frames, one colour per id (graspkit track --draw).
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/report.h"
#include "motion/track_table.h"

namespace graspkit::motion {

struct TrackDrawOptions {
  int trail_frames = 30;  // how much of each track's past path is drawn, 0..10000
  int every = 1;          // draw every Nth frame, 1..100000
};

// Writes DIR/<frame image's name>.jpg for the frames of `tracks` that have an image
// (tracks.frame_images). Frames whose image is missing are counted, not drawn. Returns the
// number of pictures written.
Result<int64_t> DrawTracks(const TrackSequence& tracks, const std::filesystem::path& dir, const TrackDrawOptions& options,
                           Report& report);

}  // namespace graspkit::motion
