// SPDX-License-Identifier: MIT
// Numbering detections across frames (graspkit track): each detection of a frame gets
// the id of the object it continues, or a new one.
//   greedy     the moving-object paper's numbering: each detection to the nearest
//              previous-frame object, pairs taken nearest first, accepted only under
//              gate_px; new ids for the rest.
//   hungarian  the same gate with the optimal (minimum total distance) assignment.
//   sort       Bewley et al. 2016: Kalman filter on centre, area and aspect, Hungarian on
//              IoU (at least `iou`), tracks reported after min_hits updates.
//   bytetrack  Zhang et al. 2022: high-score detections matched first (IoU fused with the
//              score), then the remaining tracks to low-score detections, lost tracks kept
//              for max_age frames.
// greedy and hungarian can predict where an object went since it was last seen: constant
// velocity, or, on a turntable, a rotation about its centre.
#pragma once

#include <optional>

#include "core/error.h"
#include "motion/track_table.h"

namespace graspkit::motion {

enum class TrackMethod { kGreedy, kHungarian, kSort, kByteTrack };
enum class MotionPrior { kNone, kConstantVelocity, kRotation };

struct TrackerOptions {
  TrackMethod method = TrackMethod::kGreedy;
  double gate_px = 20;   // greedy, hungarian: centre distance of a match must be under this, > 0
  // Frames a track may go unmatched and still be continued; -1 = the method's default
  // (greedy and hungarian 0: the previous frame's objects only, as the paper; sort 1;
  // bytetrack 30, its track buffer). 0..100000.
  int max_age = -1;
  // sort: updates before a track is reported (SORT's 3). greedy, hungarian: a track seen
  // fewer times is matched only after the others and ends at its first miss (so a false
  // positive's track cannot take an object from its own; tracks of the first frame count
  // as established, as SORT and ByteTrack treat them); 1 = off. -1 = the method's
  // default (sort 3, others 1). 1..1000.
  int min_hits = -1;
  double iou = 0.3;       // sort: least IoU of a match, (0, 1]
  double min_score = 0;   // greedy, hungarian, sort: detections below are ignored, [0, 1]
  double high_score = 0.5;   // bytetrack: track_thresh (first association; new tracks from + 0.1), (0, 1)
  double low_score = 0.1;    // bytetrack: detections at or below are dropped, [0, high_score)
  double match_cost = 0.8;   // bytetrack: match_thresh on 1 - IoU x score, (0, 1]
  MotionPrior motion = MotionPrior::kNone;  // greedy, hungarian
  std::optional<Point> turntable_centre;    // MotionPrior::kRotation: the platform's centre, view pixels
  // Gaps of up to this many frames inside a track are filled with boxes interpolated
  // linearly between the detections on either side (ByteTrack's post-processing), each
  // with source -1 and the lower of the two scores; 0 = none. 0..10000.
  int fill_gaps = 0;

  int MaxAge() const;
  int MinHits() const;
  // Names the field, the value and the rule.
  Status Validate() const;
};

struct TrackStats {
  int64_t tracks = 0;               // ids given
  int64_t numbered = 0;             // detections that got an id
  int64_t unnumbered = 0;           // detections left without one (low score, unconfirmed, ignored)
  int64_t filled = 0;               // boxes interpolated into gaps (fill_gaps)
  double mean_length = 0;           // frames per track, first to last
  int64_t frames = 0;
};

// Tracks one sequence. The result holds the numbered detections (box, score, category,
// source and angle copied from the detection, id set), sorted by frame.
TrackSequence TrackDetections(const TrackSequence& detections, const TrackerOptions& options, TrackStats& stats);

const char* TrackMethodName(TrackMethod method);
Result<TrackMethod> ParseTrackMethod(const std::string& name);
Result<MotionPrior> ParseMotionPrior(const std::string& name);  // none | cv | rotation

}  // namespace graspkit::motion
