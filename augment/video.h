// SPDX-License-Identifier: MIT
// One synthetic video (graspkit videos): objects cut from labelled photos ride a conveyor
// (entering upstream, leaving downstream) or a turntable (placed, turned, picked off),
// rendered frame by frame in colour with an id map, each frame's truth (id, visible box,
// visibility, true grasp) and a simulated detector's output. The grasp of every object
// is its cutout's second-moment grasp moved rigidly with it (augment/mask_grasp.h), as in
// mask sequences.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "augment/cutout.h"
#include "augment/platform.h"
#include "augment/video_config.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::augment {

struct VideoTruth {
  int id = 0;            // 1, 2, ... in order of appearance, never reused within a video
  int category_id = 0;
  Box box;               // the visible pixels' enclosing box
  Point centroid;        // of the visible pixels
  double visibility = 1;  // visible / whole object pixels (occlusion and the view's edges)
  int visible_px = 0;
  Grasp grasp;           // the true grasp (whole object, true pose)
  cv::Mat bits;          // the visible pixels (CV_8U, nonzero), a crop of the frame at `origin`
  cv::Point origin;
};

struct VideoDetection {
  Box box;
  double score = 0;
  int truth_id = -1;  // the object detected, -1 for a false positive
  cv::Mat bits;       // the detected mask (the disturbed visible pixels; a false one: empty), at `origin`
  cv::Point origin;
};

struct VideoFrame {
  int frame = 1;  // 1-based
  double time_s = 0;
  std::vector<VideoTruth> truth;           // objects with at least min_visible_px pixels
  std::vector<VideoDetection> detections;  // in the detector's (shuffled) order
  cv::Mat image;                           // BGR, when config.images
  cv::Mat ids;                             // CV_16U object id per pixel, 0 = platform (reused: copy to keep)
};

struct VideoObject {
  int id = 0;
  std::string class_name, source;
  int first_frame = 0, last_frame = 0;  // frames it was in the truth; 0 = never visible
};

struct VideoSummary {
  Motion motion;
  std::vector<VideoObject> objects;
};

class VideoMaker {
 public:
  static Result<VideoMaker> Create(const std::vector<Cutout>& cutouts, VideoConfig config);
  const VideoConfig& config() const { return config_; }
  const std::vector<std::string>& class_names() const { return class_names_; }  // category id - 1

  // Renders video `index` from its own stream (config.seed, "video", index), calling
  // `sink` with each frame in order; stops at the sink's first error.
  Result<VideoSummary> Make(uint64_t index, const std::function<Status(const VideoFrame&)>& sink, Report& report) const;

 private:
  VideoMaker(const std::vector<Cutout>& cutouts, VideoConfig config) : cutouts_(&cutouts), config_(std::move(config)) {}
  const std::vector<Cutout>* cutouts_;
  VideoConfig config_;
  std::vector<Grasp> grasps_;
  std::vector<int> category_of_cutout_;
  std::vector<std::string> class_names_;
};

}  // namespace graspkit::augment
