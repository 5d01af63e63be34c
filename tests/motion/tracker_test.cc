// SPDX-License-Identifier: MIT
#include "motion/tracker.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "motion/mot_metrics.h"

namespace graspkit::motion {
namespace {

TrackBox Det(int frame, double cx, double cy, double score = 0.9, double size = 30) {
  TrackBox row;
  row.frame = frame;
  row.box = {cx - size / 2, cy - size / 2, cx + size / 2, cy + size / 2};
  row.score = score;
  return row;
}

// Objects moving right at `speed` px per frame, 100 px apart, detections shuffled every
// frame (a detector's output order changes); truth ids 1..n.
struct Scene {
  TrackSequence truth, detections;
};

Scene Belt(int objects, int frames, double speed, double miss = 0, uint32_t seed = 1) {
  Scene scene;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int f = 1; f <= frames; ++f) {
    std::vector<TrackBox> frame_rows;
    for (int o = 0; o < objects; ++o) {
      TrackBox t = Det(f, 50 + speed * f, 60 + 100.0 * o);
      t.id = o + 1;
      scene.truth.rows.push_back(t);
      if (u(rng) < miss) continue;
      frame_rows.push_back(Det(f, 50 + speed * f, 60 + 100.0 * o));
    }
    std::shuffle(frame_rows.begin(), frame_rows.end(), rng);
    scene.detections.rows.insert(scene.detections.rows.end(), frame_rows.begin(), frame_rows.end());
  }
  scene.truth.Index();
  scene.detections.Index();
  return scene;
}

TEST(Tracker, GreedyKeepsIdsThroughReorderedDetections) {
  const Scene scene = Belt(4, 50, 3);
  TrackStats stats;
  const TrackSequence tracks = TrackDetections(scene.detections, {}, stats);
  EXPECT_EQ(stats.tracks, 4);
  EXPECT_DOUBLE_EQ(stats.mean_length, 50);
  const MotFigures m = EvaluateTracking(scene.truth, tracks, {});
  EXPECT_EQ(m.clear.idsw, 0);
  EXPECT_DOUBLE_EQ(m.identity.idf1, 1);
}

TEST(Tracker, GreedyRenumbersAfterAMissAsThePaperDoes) {
  // The paper's numbering matches against the previous frame's objects only: a missed
  // detection ends the object's id.
  Scene scene = Belt(1, 10, 3);
  std::erase_if(scene.detections.rows, [](const TrackBox& r) { return r.frame == 5; });
  scene.detections.Index();
  TrackStats stats;
  const TrackSequence tracks = TrackDetections(scene.detections, {}, stats);
  EXPECT_EQ(stats.tracks, 2);
  // Allowed to wait one frame, it keeps the id.
  TrackerOptions patient;
  patient.max_age = 1;
  TrackDetections(scene.detections, patient, stats);
  EXPECT_EQ(stats.tracks, 1);
}

TEST(Tracker, GateRefusesFarDetections) {
  const Scene scene = Belt(1, 10, 25);  // 25 px per frame, beyond the 20 px gate
  TrackStats stats;
  TrackDetections(scene.detections, {}, stats);
  EXPECT_EQ(stats.tracks, 10);
  TrackerOptions cv;
  cv.motion = MotionPrior::kConstantVelocity;  // predicted ahead, the gate holds after frame 2
  TrackDetections(scene.detections, cv, stats);
  EXPECT_EQ(stats.tracks, 10);  // the first step cannot be predicted: still split
  cv.gate_px = 30;
  TrackDetections(scene.detections, cv, stats);
  EXPECT_EQ(stats.tracks, 1);
}

TEST(Tracker, HungarianTakesBothPairsWhereGreedyTakesOne) {
  // Objects at x = 0 and 12; next frame detections at 6.5 and 25. Greedy takes the nearest
  // pair (12 -> 6.5) first and leaves 0 with nothing under the gate; the optimal assignment
  // matches 0 -> 6.5 and 12 -> 25.
  TrackSequence d;
  d.rows = {Det(1, 100, 100), Det(1, 112, 100), Det(2, 106.5, 100), Det(2, 125, 100)};
  d.Index();
  TrackStats stats;
  TrackDetections(d, {}, stats);
  EXPECT_EQ(stats.tracks, 3);
  TrackerOptions hungarian;
  hungarian.method = TrackMethod::kHungarian;
  TrackDetections(d, hungarian, stats);
  EXPECT_EQ(stats.tracks, 2);
}

TEST(Tracker, RotationPriorFollowsATurntable) {
  // An object 100 px from the centre turning 0.25 rad per frame: 25 px steps on the arc.
  TrackSequence d;
  for (int f = 1; f <= 20; ++f) d.rows.push_back(Det(f, 200 + 100 * std::cos(0.25 * f), 200 + 100 * std::sin(0.25 * f)));
  d.Index();
  TrackerOptions rotation;
  rotation.motion = MotionPrior::kRotation;
  rotation.turntable_centre = Point{200, 200};
  rotation.gate_px = 30;
  TrackStats stats;
  TrackDetections(d, rotation, stats);
  EXPECT_EQ(stats.tracks, 1);
}

TEST(Tracker, EstablishedTracksChooseBeforeTentativeOnes) {
  // An object moving 3 px a frame; at frame 5 a false detection appears where the object
  // will be next. At frame 6 the false track is nearer to the object's detection (0.2 px)
  // than the object's own track (3 px), and takes it unless tracks seen fewer than 3
  // times choose last.
  TrackSequence d;
  for (int f = 1; f <= 10; ++f) d.rows.push_back(Det(f, 100 + 3 * f, 100));
  d.rows.push_back(Det(5, 118.2, 100, 0.4));
  d.Index();
  TrackSequence truth;
  for (int f = 1; f <= 10; ++f) {
    truth.rows.push_back(Det(f, 100 + 3 * f, 100));
    truth.rows.back().id = 1;
  }
  truth.Index();
  TrackerOptions o;
  o.method = TrackMethod::kHungarian;
  TrackStats stats;
  EXPECT_EQ(EvaluateTracking(truth, TrackDetections(d, o, stats), {}).clear.idsw, 1);
  o.min_hits = 3;
  EXPECT_EQ(EvaluateTracking(truth, TrackDetections(d, o, stats), {}).clear.idsw, 0);
  EXPECT_EQ(stats.tracks, 2);  // the false one lived a frame
}

TEST(Tracker, SortReportsTracksAfterMinHits) {
  TrackSequence d;
  for (int f = 1; f <= 10; ++f) d.rows.push_back(Det(f, 100 + 2 * f, 100));
  for (int f = 6; f <= 10; ++f) d.rows.push_back(Det(f, 300, 300 + 2 * f));  // appears at frame 6
  d.Index();
  TrackerOptions sort;
  sort.method = TrackMethod::kSort;
  TrackStats stats;
  const TrackSequence tracks = TrackDetections(d, sort, stats);
  EXPECT_EQ(stats.tracks, 2);
  int first_of_second = 99;
  for (const TrackBox& r : tracks.rows)
    if (r.id == 2) first_of_second = std::min(first_of_second, r.frame);
  EXPECT_EQ(first_of_second, 9);  // born at 6, three more updates (7, 8, 9) before it is reported
  EXPECT_EQ(stats.unnumbered, 3);
}

TEST(Tracker, ByteTrackContinuesThroughLowScoreDetections) {
  // An object whose detector score drops to 0.3 for frames 5-8 (partly hidden).
  TrackSequence d;
  for (int f = 1; f <= 12; ++f) d.rows.push_back(Det(f, 100 + 3 * f, 100, f >= 5 && f <= 8 ? 0.3 : 0.9));
  d.Index();
  TrackerOptions byte;
  byte.method = TrackMethod::kByteTrack;
  TrackStats stats;
  const TrackSequence tracks = TrackDetections(d, byte, stats);
  EXPECT_EQ(stats.tracks, 1);
  EXPECT_EQ(stats.numbered, 12);
  // Greedy ignoring detections under 0.5 loses the object and numbers it anew.
  TrackerOptions greedy;
  greedy.min_score = 0.5;
  TrackDetections(d, greedy, stats);
  EXPECT_EQ(stats.tracks, 2);
}

TEST(Tracker, ByteTrackKeepsALostTrackForItsBuffer) {
  TrackSequence d;
  for (int f = 1; f <= 30; ++f)
    if (f < 10 || f > 14) d.rows.push_back(Det(f, 100 + 1 * f, 100));
  d.Index();
  TrackerOptions byte;
  byte.method = TrackMethod::kByteTrack;
  TrackStats stats;
  TrackDetections(d, byte, stats);
  EXPECT_EQ(stats.tracks, 1);
  byte.max_age = 2;  // a buffer shorter than the gap
  TrackDetections(d, byte, stats);
  EXPECT_EQ(stats.tracks, 2);
}

TEST(Tracker, OptionsNameTheirRule) {
  TrackerOptions o;
  o.gate_px = 0;
  EXPECT_EQ(o.Validate().error().message, "gate_px: value must be > 0, got 0");
  o = {};
  o.motion = MotionPrior::kRotation;
  EXPECT_EQ(o.Validate().error().message, "motion: rotation needs the turntable's centre (turntable_centre)");
  o = {};
  o.low_score = 0.6;
  EXPECT_EQ(o.Validate().error().message, "low_score: value must be within [0, high_score = 0.5), got 0.6");
  EXPECT_FALSE(ParseTrackMethod("kalman"));
}

}  // namespace
}  // namespace graspkit::motion
