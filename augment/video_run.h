// SPDX-License-Identifier: MIT
// graspkit videos: synthetic videos in MOTChallenge's layout, with graspkit's own truth.
//   DST/video_0000/img1/000001.jpg ...   colour frames (config.images)
//   DST/video_0000/masks/000001.png ...  16-bit id maps, 0 = platform (config.images)
//   DST/video_0000/gt/gt.txt             truth: frame,id,left,top,width,height,1,class,visibility
//   DST/video_0000/det/det.txt           the simulated detector: frame,-1,left,top,width,height,score,-1,-1,-1
//   DST/video_0000/gt/gt.json, det/det.json  with frames: both as COCO instances with masks
//                                        (track_id on the truth, score on the detections)
//   DST/video_0000/seqinfo.ini           name, imDir, frameRate, seqLength, imWidth, imHeight, imExt
//   DST/video_0000/truth.json            motion, objects, and per frame every object's id, box,
//                                        centroid, visibility and true grasp
//   DST.graspkit.json                    the effective configuration
// Videos are made in parallel; each from its own stream, so the bytes do not depend on the
// thread count.
#pragma once

#include <filesystem>
#include <optional>

#include "augment/video.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::augment {

struct VideoOptions {
  std::filesystem::path objects;  // labelled objects (polygons or masks), any format
  formats::ReadOptions read;
  std::filesystem::path config;   // videos.yaml; empty = every default
  std::optional<PlatformKind> platform;
  std::optional<int> frames;
  std::optional<uint64_t> seed;
  std::optional<bool> images;
  int64_t count = 1;  // videos
  int threads = 0;
  bool progress = false;
  Overwrite overwrite = Overwrite::kNo;
};

Status Videos(const std::filesystem::path& destination, const VideoOptions& options, Report& report);

}  // namespace graspkit::augment
