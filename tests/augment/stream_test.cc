// SPDX-License-Identifier: MIT
// Determinism and streaming: the same seed gives byte-identical images and labels with 1
// or 2 threads and in any order.
#include "augment/stream.h"

#include <map>
#include <mutex>

#include <gtest/gtest.h>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "augment/config.h"
#include "tests/augment/scene.h"

namespace graspkit::augment {
namespace {

struct Memory {
  std::map<std::string, std::string> in, out;
  std::mutex mutex;

  StreamIo Io() {
    StreamIo io;
    io.read = [this](const Sample& s) -> Result<std::string> {
      auto it = in.find(s.image_path);
      if (it == in.end()) return Fail("no such image", s.image_path);
      return it->second;
    };
    io.write = [this](const Sample& s, const std::string& bytes) -> Status {
      std::lock_guard<std::mutex> lock(mutex);
      out[s.image_path] = bytes;
      return {};
    };
    return io;
  }
};

std::vector<Sample> MakeSamples(Memory& memory, int count) {
  const testing::Scene scene = testing::MakeScene();
  std::vector<Sample> samples;
  for (int i = 0; i < count; ++i) {
    cv::Mat colour;
    cv::Mat channels[] = {scene.labels * (20 + i), scene.labels * 40, 255 - scene.labels * (30 + 5 * i)};
    cv::merge(channels, 3, colour);
    Sample s;
    s.image_path = fmt::format("img/{:02d}{}", i, i % 2 ? ".png" : ".jpg");
    s.width = colour.cols;
    s.height = colour.rows;
    s.objects = scene.objects;
    std::vector<uint8_t> bytes;
    cv::imencode(i % 2 ? ".png" : ".jpg", colour, bytes);
    memory.in[s.image_path] = std::string(bytes.begin(), bytes.end());
    samples.push_back(std::move(s));
  }
  return samples;
}

Pipeline MakePipeline() {
  Result<PipelineConfig> config = ParseConfig(R"(seed: 11
copies: 3
keep_original: true
transforms:
  - {type: hflip, p: 0.5}
  - {type: rotate, p: 0.5, degrees: [-20, 20]}
  - {type: perspective, p: 0.2}
  - {type: crop, p: 0.3, scale: [0.6, 0.9]}
  - {type: gaussian_blur, p: 0.3}
  - {type: gaussian_noise, p: 0.5, std: [3, 9]}
  - {type: hsv, p: 0.3}
  - {type: jpeg, p: 0.2}
)",
                                              "test.yaml");
  EXPECT_TRUE(config) << config.error().ToString();
  return std::move(*Pipeline::Create(std::move(*config)));
}

TEST(AugmentSamples, SameSeedGivesIdenticalBytesWithOneOrTwoThreadsAndAnyOrder) {
  const Pipeline pipeline = MakePipeline();
  Memory one, two, reversed;
  const std::vector<Sample> samples = MakeSamples(one, 8);
  two.in = reversed.in = one.in;
  Report report_one, report_two, report_reversed;
  Result<std::vector<Sample>> out_one = AugmentSamples(pipeline, samples, one.Io(), {.threads = 1}, report_one);
  Result<std::vector<Sample>> out_two = AugmentSamples(pipeline, samples, two.Io(), {.threads = 2}, report_two);
  const std::vector<Sample> backwards(samples.rbegin(), samples.rend());
  Result<std::vector<Sample>> out_rev = AugmentSamples(pipeline, backwards, reversed.Io(), {.threads = 2}, report_reversed);
  ASSERT_TRUE(out_one && out_two && out_rev);

  ASSERT_EQ(one.out.size(), 8u * 4u);  // the original and 3 copies each
  EXPECT_TRUE(one.out == two.out);
  EXPECT_TRUE(one.out == reversed.out);
  EXPECT_EQ(*out_one, *out_two);
  EXPECT_EQ(report_one.ToText(), report_two.ToText());
  std::map<std::string, Sample> by_path;
  for (const Sample& s : *out_one) by_path[s.image_path] = s;
  for (const Sample& s : *out_rev) EXPECT_EQ(s, by_path.at(s.image_path)) << s.image_path;
  // Copies differ from each other and the original is kept byte for byte.
  EXPECT_NE(one.out.at("img/00_aug1.jpg"), one.out.at("img/00_aug2.jpg"));
  EXPECT_EQ(one.out.at("img/00.jpg"), one.in.at("img/00.jpg"));
  EXPECT_EQ((*out_one)[1].image_path, "img/00_aug1.jpg");
}

TEST(AugmentSamples, ImageOfTheWrongSizeStopsTheRunOrIsSkippedWhenLenient) {
  const Pipeline pipeline = MakePipeline();
  Memory memory;
  std::vector<Sample> samples = MakeSamples(memory, 3);
  samples[1].width = 100;
  Report report;
  Result<std::vector<Sample>> strict = AugmentSamples(pipeline, samples, memory.Io(), {.threads = 2}, report);
  ASSERT_FALSE(strict);
  EXPECT_EQ(strict.error().ToString(), "img/01.png: the labels are for a 100x480 image but the image is 640x480");
  Report lenient_report;
  Result<std::vector<Sample>> lenient =
      AugmentSamples(pipeline, samples, memory.Io(), {.threads = 2, .lenient = true}, lenient_report);
  ASSERT_TRUE(lenient);
  EXPECT_EQ(lenient->size(), 8u);
  EXPECT_EQ(lenient_report.CountOf("images skipped (could not be augmented)"), 1);
}

TEST(CopyPaths, NameCopiesBesideTheOriginalWithDistinctStems) {
  const std::vector<std::string> samples = {
      "a/b/x.jpg",
      "c/x_aug1.png",  // already an augmented copy: its stem is taken
      "y.png",
      "d/x.png",  // same stem as a/b/x.jpg
  };
  const auto paths = CopyPaths(samples, 2);
  EXPECT_EQ(paths[0], (std::vector<std::string>{"a/b/x_aug1_2.jpg", "a/b/x_aug2.jpg"}));
  EXPECT_EQ(paths[1], (std::vector<std::string>{"c/x_aug1_aug1.png", "c/x_aug1_aug2.png"}));
  EXPECT_EQ(paths[2], (std::vector<std::string>{"y_aug1.png", "y_aug2.png"}));
  EXPECT_EQ(paths[3], (std::vector<std::string>{"d/x_aug1_3.png", "d/x_aug2_2.png"}));
  // The same names whatever the order of the samples.
  const std::vector<std::string> reversed(samples.rbegin(), samples.rend());
  EXPECT_EQ(CopyPaths(reversed, 2)[0], paths[3]);
}

}  // namespace
}  // namespace graspkit::augment
