// SPDX-License-Identifier: MIT
#include "augment/video.h"

#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "augment/video_config.h"
#include "tests/augment/synth_fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

using testing::CutoutOf;
using testing::Rect;

std::vector<Cutout> Objects() {
  return {CutoutOf(Rect(40, 60, 120, 90), "slab", {40, 200, 40}), CutoutOf(testing::Star({100, 80}, 30, 15), "star", {200, 40, 40})};
}

VideoConfig Small(PlatformKind kind) {
  VideoConfig c;
  c.platform.kind = kind;
  c.size = {320, 240};
  c.frames = 120;
  c.platform.px_per_cm = 8;
  c.platform.conveyor.speed_cm_s = {8, 12};
  c.platform.turntable.radius_cm = {4, 10};
  c.object_scale = {0.6, 0.8};
  c.initial_objects = {3, 3};
  c.arrivals_per_s = 2;
  return c;
}

struct Recorded {
  std::vector<VideoFrame> frames;
  VideoSummary summary;
};

Recorded Record(const VideoMaker& maker, uint64_t index) {
  Recorded r;
  Report report;
  r.summary = *maker.Make(index, [&](const VideoFrame& f) -> Status {
    r.frames.push_back(f);
    r.frames.back().image = f.image.clone();
    r.frames.back().ids = f.ids.clone();
    return {};
  }, report);
  return r;
}

TEST(Video, TruthBoxesAreTheVisiblePixelsOfEachId) {
  const std::vector<Cutout> cutouts = Objects();
  const VideoMaker maker = *VideoMaker::Create(cutouts, Small(PlatformKind::kConveyor));
  const Recorded r = Record(maker, 0);
  ASSERT_EQ(r.frames.size(), 120u);
  int checked = 0;
  for (const VideoFrame& f : r.frames)
    for (const VideoTruth& t : f.truth) {
      const cv::Mat bits = f.ids == t.id;
      const cv::Rect box = cv::boundingRect(bits);
      EXPECT_EQ(t.box, (Box{double(box.x), double(box.y), double(box.x + box.width), double(box.y + box.height)}));
      EXPECT_EQ(t.visible_px, cv::countNonZero(bits));
      EXPECT_GT(t.visibility, 0);
      EXPECT_LE(t.visibility, 1);
      ++checked;
    }
  EXPECT_GT(checked, 200);
}

TEST(Video, ConveyorObjectsMoveWithTheBeltAndEnterAndLeave) {
  const std::vector<Cutout> cutouts = Objects();
  VideoConfig config = Small(PlatformKind::kConveyor);
  config.images = false;
  const VideoMaker maker = *VideoMaker::Create(cutouts, config);
  const Recorded r = Record(maker, 1);
  const Point step = r.summary.motion.velocity_px_s * (1 / config.fps);
  std::map<int, Grasp> last;
  int steps = 0;
  for (const VideoFrame& f : r.frames) {
    for (const VideoTruth& t : f.truth) {
      if (auto it = last.find(t.id); it != last.end() && it->second.cx != 0) {
        EXPECT_NEAR(t.grasp.cx - it->second.cx, step.x, 1e-9);
        EXPECT_NEAR(t.grasp.cy - it->second.cy, step.y, 1e-9);
        ++steps;
      }
      last[t.id] = t.grasp;
    }
    std::map<int, Grasp> seen;
    for (const VideoTruth& t : f.truth) seen[t.id] = last[t.id];
    last = seen;  // only consecutive frames
  }
  EXPECT_GT(steps, 100);
  bool entered = false, left = false;
  for (const VideoObject& o : r.summary.objects) {
    entered = entered || o.first_frame > 1;
    left = left || (o.last_frame > 0 && o.last_frame < config.frames);
  }
  EXPECT_TRUE(entered);
  EXPECT_TRUE(left);
}

TEST(Video, AQuietDetectorSeesExactlyTheTruth) {
  const std::vector<Cutout> cutouts = Objects();
  VideoConfig config = Small(PlatformKind::kTurntable);
  config.detector.miss_p = config.detector.false_positive_p = 0;
  config.detector.centre_jitter_px = config.detector.size_jitter = 0;
  config.detector.mask.p = 0;
  config.detector.reorder = false;
  const VideoMaker maker = *VideoMaker::Create(cutouts, config);
  const Recorded r = Record(maker, 2);
  for (const VideoFrame& f : r.frames) {
    ASSERT_EQ(f.detections.size(), f.truth.size());
    for (size_t k = 0; k < f.truth.size(); ++k) {
      EXPECT_EQ(f.detections[k].truth_id, f.truth[k].id);
      EXPECT_NEAR(f.detections[k].box.x0, f.truth[k].box.x0, 1e-9);
      EXPECT_NEAR(f.detections[k].box.y1, f.truth[k].box.y1, 1e-9);
    }
  }
}

TEST(Video, TheDetectorMissesAndInventsAtItsRates) {
  const std::vector<Cutout> cutouts = Objects();
  VideoConfig config = Small(PlatformKind::kTurntable);
  config.frames = 2000;
  config.images = false;
  config.detector.miss_p = 0.1;
  config.detector.false_positive_p = 0.05;
  const VideoMaker maker = *VideoMaker::Create(cutouts, config);
  const Recorded r = Record(maker, 3);
  double truths = 0, hits = 0, ghosts = 0;
  for (const VideoFrame& f : r.frames) {
    truths += f.truth.size();
    for (const VideoDetection& d : f.detections) (d.truth_id < 0 ? ghosts : hits) += 1;
  }
  EXPECT_NEAR(1 - hits / truths, 0.1, 0.02);
  EXPECT_NEAR(ghosts / truths, 0.05, 0.01);
}

TEST(Video, SameStreamSameVideo) {
  const std::vector<Cutout> cutouts = Objects();
  const VideoMaker maker = *VideoMaker::Create(cutouts, Small(PlatformKind::kTurntable));
  const Recorded a = Record(maker, 4), b = Record(maker, 4), c = Record(maker, 5);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_EQ(cv::norm(a.frames[60].image, b.frames[60].image, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.frames[60].image, c.frames[60].image, cv::NORM_INF), 0);
}

TEST(VideoConfig, BadKeysAreNamed) {
  EXPECT_EQ(ParseVideoConfig("frames: 0\n", "v.yaml").error().ToString(),
            "v.yaml:line 1, frames: value must be within [1, 1000000], got 0");
  EXPECT_FALSE(ParseVideoConfig("detector: {miss_p: 2}\n", "v.yaml"));
  EXPECT_FALSE(ParseVideoConfig("detector: {mask_noise: {p: -1}}\n", "v.yaml"));
  EXPECT_FALSE(ParseVideoConfig("framez: 3\n", "v.yaml"));
  const auto round = ParseVideoConfig(WriteVideoConfig(VideoConfig{}), "effective");
  ASSERT_TRUE(round) << round.error().ToString();
}

// Every key of the effective configuration (three levels deep) is in docs/motion.md.
TEST(VideoConfig, EveryKeyIsDocumented) {
  const std::string yaml = WriteVideoConfig(VideoConfig{});
  const std::string docs = graspkit::testing::ReadText(graspkit::testing::SourceDir() / "docs" / "motion.md");
  std::vector<std::string> stack;
  std::istringstream lines(yaml);
  static const std::regex kKey(R"(^( *)([A-Za-z_]+):(.*)$)");
  int keys = 0;
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, kKey)) continue;
    const size_t depth = m[1].length() / 2;
    stack.resize(depth);
    stack.push_back(m[2]);
    if (m[3].str().find_first_not_of(" ") == std::string::npos) continue;  // a map of keys
    std::string path;
    for (const std::string& part : stack) path += (path.empty() ? "" : ".") + part;
    EXPECT_NE(docs.find("`" + path + "`"), std::string::npos) << path << " is not in docs/motion.md";
    ++keys;
  }
  EXPECT_GT(keys, 25);
}

}  // namespace
}  // namespace graspkit::augment
