// SPDX-License-Identifier: MIT
// `graspkit augment` end to end, through the real binary.
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry_ops.h"
#include "formats/format.h"
#include "tests/augment/scene.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

namespace fs = std::filesystem;
using graspkit::testing::RunGraspkit;
using graspkit::testing::TempDir;

// A LabelMe dataset of `count` JPEG photos of the test scene (polygons and boxes).
fs::path WriteDataset(const TempDir& dir, int count) {
  const testing::Scene scene = testing::MakeScene();
  Dataset dataset;
  dataset.root = dir / "raw";
  fs::create_directories(dataset.root);
  const int polygon_class = dataset.AddCategory("part");
  const int box_class = dataset.AddCategory("tray");
  for (int i = 0; i < count; ++i) {
    Sample s;
    s.image_path = fmt::format("{:03d}.jpg", i);
    s.width = 640, s.height = 480;
    cv::Mat colour;
    cv::Mat planes[] = {scene.labels * 40 + i, scene.labels * 20, 200 - scene.labels * 30};
    cv::merge(planes, 3, colour);
    cv::imwrite((dataset.root / s.image_path).string(), colour);
    for (const Object& o : scene.objects) {
      Object copy = o;
      const GeometryKind kind = KindOf(o.geometry);
      if (kind == GeometryKind::kMask || kind == GeometryKind::kCircle) continue;  // LabelMe: polygons, rectangles
      if (kind == GeometryKind::kRotatedBox) copy.geometry = PolygonOf(std::get<RotatedBox>(o.geometry));
      copy.category_id = kind == GeometryKind::kBox ? box_class : polygon_class;
      s.objects.push_back(copy);
    }
    dataset.samples.push_back(s);
  }
  formats::WriteOptions write;
  write.format = formats::Format::kLabelMe;
  Report report;
  const Status written = formats::Write(dataset, dir / "labelme", write, report);
  EXPECT_TRUE(written) << written.error().ToString();
  return dir / "labelme";
}

std::map<std::string, std::string> Files(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = graspkit::testing::ReadText(entry.path());
  return files;
}

constexpr const char* kPipeline = R"(seed: 5
copies: 2
transforms:
  - {type: hflip, p: 0.5}
  - {type: rotate, p: 0.7, degrees: [-10, 10]}
  - {type: crop, p: 0.4, scale: [0.7, 0.9]}
  - {type: gaussian_blur, p: 0.3}
  - {type: gaussian_noise, p: 0.3, std: [2, 8]}
)";

TEST(AugmentCommand, SameSeedGivesIdenticalOutputWithOneOrTwoThreads) {
  TempDir dir;
  const fs::path source = WriteDataset(dir, 6);
  graspkit::testing::WriteText(dir / "p.yaml", kPipeline);
  for (const char* threads : {"1", "2"}) {
    const auto r = RunGraspkit({"augment", source.string(), (dir / ("out" + std::string(threads))).string(), "--config",
                                (dir / "p.yaml").string(), "--threads", threads, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("augmented 6 images into 12"), std::string::npos) << r.out;
  }
  const auto one = Files(dir / "out1"), two = Files(dir / "out2");
  EXPECT_EQ(one.size(), 24u);  // 12 images and 12 label files
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(fs::exists(dir / "out1.graspkit.json"));
}

TEST(AugmentCommand, LabelsStreamToPerImageFormatsAndAreHeldForCoco) {
  TempDir dir;
  const fs::path source = WriteDataset(dir, 3);
  graspkit::testing::WriteText(dir / "p.yaml", kPipeline);
  for (const auto& [to, streamed] : {std::pair{"yolo-seg", true}, std::pair{"coco", false}}) {
    const auto r = RunGraspkit({"augment", source.string(), (dir / to).string(), "--config", (dir / "p.yaml").string(),
                                "--to", to, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(std::string("\"labels_streamed\": ") + (streamed ? "true" : "false")), std::string::npos)
        << to << ": " << r.out;
  }
  EXPECT_EQ(Files(dir / "yolo-seg").size(), 6u * 2 + 1) << "6 copies: images, label files, data.yaml";
}

TEST(AugmentCommand, LenientSkipOfAStreamedImageLeavesNoLabelsOfIt) {
  TempDir dir;
  const fs::path source = WriteDataset(dir, 3);
  graspkit::testing::WriteText(source / "001.jpg", "not a JPEG");
  graspkit::testing::WriteText(dir / "p.yaml", kPipeline);
  const auto strict = RunGraspkit({"augment", source.string(), (dir / "strict").string(), "--config",
                                   (dir / "p.yaml").string(), "--quiet"});
  EXPECT_NE(strict.exit_code, 0);
  EXPECT_NE(strict.err.find("001.jpg"), std::string::npos) << strict.err;
  EXPECT_FALSE(fs::exists(dir / "strict")) << "nothing half-written";
  const auto r = RunGraspkit({"augment", source.string(), (dir / "out").string(), "--config", (dir / "p.yaml").string(),
                              "--lenient", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = Files(dir / "out");
  EXPECT_EQ(files.size(), 2u * 2 * 2) << "two inputs with two copies each: images and label files";
  for (const auto& [name, bytes] : files) EXPECT_EQ(name.find("001"), std::string::npos) << name;
}

TEST(AugmentCommand, SeedAndCopiesFlagsReplaceTheConfiguration) {
  TempDir dir;
  const fs::path source = WriteDataset(dir, 2);
  graspkit::testing::WriteText(dir / "p.yaml", kPipeline);
  const auto r = RunGraspkit({"augment", source.string(), (dir / "out").string(), "--config", (dir / "p.yaml").string(),
                              "--seed", "99", "--copies", "3", "--preview", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 99"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"copies\": 3"), std::string::npos) << r.out;
  const std::string effective = graspkit::testing::ReadText(dir / "out.graspkit.json");
  EXPECT_NE(effective.find("\"seed\": 99"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out.preview" / "000_aug1.jpg"));
  EXPECT_TRUE(fs::exists(dir / "out" / "001_aug3.jpg"));
}

TEST(AugmentCommand, BadConfigurationFailsNamingFileLineAndKey) {
  TempDir dir;
  const fs::path source = WriteDataset(dir, 1);
  graspkit::testing::WriteText(dir / "p.yaml", "transforms:\n  - {type: rotate, degree: 5}\n");
  const auto r = RunGraspkit({"augment", source.string(), (dir / "out").string(), "--config", (dir / "p.yaml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (dir / "p.yaml").string() +
                       ":line 2, transforms[0].degree: unknown key 'degree' (known: p, degrees, random_sign, expand, "
                       "center, interpolation, border, fill, type)\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(AugmentCommand, ExistingOutputNeedsOverwrite) {
  TempDir dir;
  const fs::path source = WriteDataset(dir, 1);
  graspkit::testing::WriteText(dir / "p.yaml", kPipeline);
  fs::create_directories(dir / "out");
  const auto r = RunGraspkit({"augment", source.string(), (dir / "out").string(), "--config", (dir / "p.yaml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (dir / "out").string() + ": the output exists (use --overwrite to replace it)\n");
  const auto again = RunGraspkit(
      {"augment", source.string(), (dir / "out").string(), "--config", (dir / "p.yaml").string(), "--overwrite"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  // Nothing of the temporary image folder is left beside the output.
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".out.augment-"), std::string::npos);
}

TEST(AugmentCommand, HelpStatesTheConventions) {
  const auto r = RunGraspkit({"augment", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("positive = clockwise"), std::string::npos);
  EXPECT_NE(r.out.find("--preview"), std::string::npos);
}

}  // namespace
}  // namespace graspkit::augment
