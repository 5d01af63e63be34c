// SPDX-License-Identifier: MIT
// graspkit predict --tracks: future grasp points of every tracked object at every frame
// where its track has the last T observations `interval` frames apart, by a physics
// baseline (motion/predict.h), in the schema eval --metric prediction reads. The tracks
// are anything motion::ReadTracks reads (graspkit track's output, MOTChallenge results or
// truth, datasets with track ids); centres are boxes' centres or masks' and polygons'
// centroids, angles those of rotated boxes (none from plain boxes).
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/format.h"
#include "motion/predict.h"

namespace graspkit::motion {

struct PredictTracksOptions {
  std::filesystem::path tracks;
  std::filesystem::path out;           // predictions .json
  std::filesystem::path future_truth;  // optional: where each predicted track really went (same schema)
  formats::ReadOptions read;
  PredictOptions physics;
  int frames = 3;          // T observations, 1..64
  int horizon = 5;         // K steps, 1..1000
  int interval = 20;       // camera frames between observations and between steps, 1..1000000
  double fps = 40;         // (0, 10000]
  int every = 1;           // predict at every Nth frame of a track, 1..1000000
  Overwrite overwrite = Overwrite::kNo;
  Status Validate() const;
};

// Sample ids are "<sequence>/<track id>/<frame>"; objects seen at one frame of one
// sequence form one group (they ride one platform: circle shares their turntable).
Status RunPredictTracks(const PredictTracksOptions& options, Report& report);

}  // namespace graspkit::motion
