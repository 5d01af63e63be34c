// SPDX-License-Identifier: MIT
// Boxes over the frames of one video, with the id of the object each belongs to: what the
// trackers read (detections, id -1) and write (tracks), and what the tracking metrics
// compare (truth against tracks). A compact table, not a core::Dataset: 10,000 frames of
// 20 objects are 200,000 rows, read, tracked and scored in a fraction of a second.
//
// MOTChallenge text (MOT15-MOT20, TrackEval's input), one row per box, comma separated
// (blanks also accepted):
//   truth:   frame, id, bb_left, bb_top, bb_width, bb_height, consider, class, visibility
//   results: frame, id, bb_left, bb_top, bb_width, bb_height, conf, x, y, z
//   (det.txt is results with id -1). Frames count from 1.
// Boxes are taken as continuous pixel coordinates, unshifted, as TrackEval, SORT and
// ByteTrack use them (IoU does not depend on the shift as long as both sides agree).
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace graspkit::motion {

// The largest frame number read (a 3.8-day video at 30 fps): frames are indexed densely.
constexpr int kMaxFrame = 10'000'000;

struct TrackBox {
  int frame = 1;  // 1-based
  int id = -1;    // object or track id; -1 = not numbered (a detection)
  Box box;
  double score = 1;        // detection confidence; truth: MOT's consider flag (0 = ignore)
  int category = -1;       // truth: MOT's class column; graspkit inputs: category id; -1 none
  double visibility = -1;  // truth's visibility column, -1 when absent
  double angle_rad = NAN;  // a rotated box's or mask's angle when the input has one
  int source = -1;         // the object's index in its frame of the source dataset, -1 none
  Point centroid{NAN, NAN};  // a mask's or polygon's centroid when the input has one

  // The centre trackers measure distances between: the centroid when known, else the box's.
  Point Centre() const {
    return std::isnan(centroid.x) ? Point{(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2} : centroid;
  }
};

struct TrackSequence {
  std::string name;
  int frames = 0;                        // frames 1..frames (may be more than any row names)
  std::vector<std::string> frame_images;  // each frame's image file when known (for drawing), else empty
  std::vector<TrackBox> rows;            // sorted by frame, file order within a frame

  // Row range [first, last) of frame `frame` (1..frames); call Index() after editing rows.
  std::pair<size_t, size_t> FrameRows(int frame) const { return {starts_[frame - 1], starts_[frame]}; }
  // Sorts rows by frame (stable), sets frames to at least the largest frame, and indexes.
  void Index();

 private:
  std::vector<size_t> starts_;
};

enum class MotRole { kTruth, kResults };

// Parses MOTChallenge text. Fails naming the file and line on a short row, a non-number,
// NaN or infinity, a frame below 1, a negative width or height, or (truth and numbered
// results) an id given twice in one frame.
Result<TrackSequence> ParseMot(std::string_view text, const std::string& path, MotRole role);
Result<TrackSequence> ReadMot(const std::filesystem::path& path, MotRole role);

// MOTChallenge results rows (frame, id, left, top, width, height, conf, -1, -1, -1); box
// numbers to ten significant digits, the confidence exact.
std::string FormatMot(const TrackSequence& sequence);

}  // namespace graspkit::motion
