// SPDX-License-Identifier: MIT
#include "augment/sequence_run.h"

#include <cmath>

#include <gtest/gtest.h>

#include "augment/npy.h"
#include "tests/augment/synth_fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

using graspkit::testing::ReadText;
using graspkit::testing::TempDir;
using graspkit::testing::WriteText;
using testing::CutoutOf;
using testing::Rect;

std::vector<Cutout> Sources() {
  return {CutoutOf(Rect(40, 60, 160, 100), "slab", {255, 255, 255}, true), CutoutOf(testing::Star({100, 80}, 50, 25), "star", {255, 255, 255})};
}

SequenceConfig Small() {
  SequenceConfig config;
  config.size = {48, 40};
  config.object_scale = {0.1, 0.15};
  config.objects = {1, 2};
  config.shard_size = 10;
  config.noise.p = 0.5;
  config.noise.boundary_jitter_px = 1;
  config.frame_jitter_px = 0.5;
  return config;
}

TEST(WriteSequences, WritesShardsOfMasksAndLabels) {
  const std::vector<Cutout> cutouts = Sources();
  SequenceConfig config = Small();
  config.png = true;
  const SequenceMaker maker = *SequenceMaker::Create(cutouts, config);
  TempDir dir;
  Report report;
  ASSERT_TRUE(WriteSequences(maker, {.count = 25}, dir / "seq", report));
  for (const auto& [shard, n] : std::vector<std::pair<std::string, int>>{{"shard_00000", 10}, {"shard_00001", 10}, {"shard_00002", 5}}) {
    const auto masks = ReadNpy(dir / "seq" / (shard + ".npy"));
    ASSERT_TRUE(masks) << masks.error().ToString();
    EXPECT_EQ(masks->shape, (std::vector<int64_t>{n, 3, 40, 48}));
    const auto labels = nlohmann::json::parse(ReadText(dir / "seq" / (shard + ".json")));
    EXPECT_EQ(labels["masks"], shard + ".npy");
    EXPECT_EQ(labels["px_per_cm"], 4);
    // The evaluator's `prediction` schema: one entry per object, id, class, steps.
    ASSERT_GE(labels["samples"].size(), static_cast<size_t>(n));
    const auto& entry = labels["samples"][0];
    EXPECT_EQ(entry["object"], 1);
    EXPECT_EQ(entry["id"], entry["sample"].get<std::string>() + "#1");  // objects [1, 2]: ids name the object
    EXPECT_EQ(entry["steps"].size(), 5u);
    EXPECT_DOUBLE_EQ(entry["steps"][0]["t_s"], 1.5);  // frame 2 at 1 s, then 20 frames at 40 fps
    const double angle = entry["steps"][0]["angle_deg"], sin2 = entry["steps"][0]["sin2"], cos2 = entry["steps"][0]["cos2"];
    EXPECT_NEAR(std::sin(2 * angle * M_PI / 180), sin2, 1e-5);
    EXPECT_NEAR(std::cos(2 * angle * M_PI / 180), cos2, 1e-5);
    EXPECT_EQ(entry["frames"].size(), 3u);
  }
  const auto last = nlohmann::json::parse(ReadText(dir / "seq" / "shard_00002.json"));
  EXPECT_EQ(last["samples"].back()["sample"], "000024");
  EXPECT_EQ(last["samples"].back()["index"], 4);
  EXPECT_TRUE(fs::exists(dir / "seq" / "png" / "000024_f2.png"));
  EXPECT_EQ(report.figures()["shards"], 3);
}

TEST(WriteSequences, SameBytesWithOneOrTwoThreads) {
  const std::vector<Cutout> cutouts = Sources();
  const SequenceMaker maker = *SequenceMaker::Create(cutouts, Small());
  TempDir dir;
  Report report;
  ASSERT_TRUE(WriteSequences(maker, {.count = 45, .threads = 1}, dir / "one", report));
  ASSERT_TRUE(WriteSequences(maker, {.count = 45, .threads = 2}, dir / "two", report));
  for (const std::string name : {"shard_00000.npy", "shard_00000.json", "shard_00004.npy", "shard_00004.json"})
    EXPECT_EQ(ReadText(dir / "one" / name), ReadText(dir / "two" / name)) << name;
}

TEST(WriteSequences, RefusesAnExistingOutputAndABadCount) {
  const std::vector<Cutout> cutouts = Sources();
  const SequenceMaker maker = *SequenceMaker::Create(cutouts, Small());
  TempDir dir;
  fs::create_directories(dir / "seq");
  Report report;
  const Status exists = WriteSequences(maker, {.count = 1}, dir / "seq", report);
  ASSERT_FALSE(exists);
  const Status negative = WriteSequences(maker, {.count = -3}, dir / "other", report);
  ASSERT_FALSE(negative);
  EXPECT_EQ(negative.error().ToString(), "count must be at least 1, got -3");
  EXPECT_FALSE(fs::exists(dir / "other"));
}

TEST(Npy, HeaderIsWhatNumpyWrites) {
  // numpy.save of np.zeros((2, 3, 4, 5), np.uint8) writes this header (numpy 1.24).
  const std::string dict = "{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4, 5), }";
  EXPECT_EQ(NpyHeader({2, 3, 4, 5}), std::string("\x93NUMPY\x01\x00v\x00", 10) + dict + std::string(128 - 10 - 65 - 1, ' ') + "\n");
  EXPECT_NE(NpyHeader({7}).find("'shape': (7,), }"), std::string::npos);
}

TEST(Npy, RoundTrip) {
  TempDir dir;
  const std::vector<uint8_t> data = {1, 2, 3, 4, 5, 6};
  ASSERT_TRUE(WriteNpy(dir / "a.npy", {2, 3}, data.data()));
  const auto back = ReadNpy(dir / "a.npy");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(std::vector<uint8_t>(back->data(), back->data() + back->size()), data);
}

// A header of `dict` and `data` bytes, as a hostile or broken file could carry them.
std::filesystem::path NpyFile(const std::filesystem::path& dir, const std::string& dict, size_t data) {
  std::string header = std::string("\x93NUMPY\x01\x00", 8);
  header += static_cast<char>(dict.size() & 0xff);
  header += static_cast<char>(dict.size() >> 8);
  WriteText(dir / "x.npy", header + dict + std::string(data, '\0'));
  return dir / "x.npy";
}

TEST(Npy, ShapesThatDoNotFitTheFileAreRefusedWithoutOverflow) {
  TempDir dir;
  const std::string start = "{'descr': '|u1', 'fortran_order': False, 'shape': (";
  for (const std::string& dims : {"99999999999999999999999, 1", "4294967296, 4294967296, 16", "3, 3"}) {
    const auto read = ReadNpy(NpyFile(dir.path(), start + dims + "), }\n", 6));
    ASSERT_FALSE(read) << dims;
    EXPECT_NE(read.error().message.find(dims == "99999999999999999999999, 1" ? "not a tuple of whole numbers" : "needs"),
              std::string::npos) << read.error().message;
  }
  const auto empty_axis = ReadNpy(NpyFile(dir.path(), start + "0, 4294967296, 4294967296), }\n", 0));
  ASSERT_TRUE(empty_axis) << empty_axis.error().message;
  EXPECT_EQ(empty_axis->size(), 0u);
}

TEST(Npy, ALongHeaderIsReadWithoutRecursion) {
  TempDir dir;
  const std::string start = "{'descr': '|u1', 'fortran_order': False, 'shape': (";
  const auto read = ReadNpy(NpyFile(dir.path(), start + std::string(60000, ' ') + "2, 3), }\n", 6));
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->shape, (std::vector<int64_t>{2, 3}));
  EXPECT_FALSE(ReadNpy(NpyFile(dir.path(), "{'descr': '<f4', 'fortran_order': False, 'shape': (6,), }\n", 24)));
}

}  // namespace
}  // namespace graspkit::augment
