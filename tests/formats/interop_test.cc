// SPDX-License-Identifier: MIT
// Real files from other tools (../shared/data): graspkit must agree with what those tools
// wrote, apart from the documented convention differences stated in each test.
#include <array>
#include <map>
#include <sstream>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "formats/format.h"
#include "formats/indexed_png.h"
#include "formats/read_support.h"
#include "formats/voc.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::TempDir;

// labelme's examples/bbox_detection: labelme2voc.py wrote data_dataset_voc from
// data_annotated. Documented differences: labelme2voc does not shift to VOC's 1-based
// pixels (graspkit's default adds 1 to xmin and ymin; with --voc-offset zero the numbers
// are identical), and it writes <pose/>, <truncated/>, <difficult/> empty where graspkit
// writes 0.
TEST(LabelMeInterop, BoxesToVocAgreeWithLabelme2voc) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const fs::path root = data / "labelme/bbox_detection";
  Report report;
  const Result<Dataset> labelme = Read(root / "data_annotated", ReadOptions{}, report);
  ASSERT_TRUE(labelme) << labelme.error().ToString();
  for (VocOffset offset : {VocOffset::kZeroBased, VocOffset::kOneBased}) {
    TempDir tmp;
    WriteOptions write;
    write.format = Format::kVoc;
    write.images = ImageMode::kNone;
    write.voc_offset = offset;
    ASSERT_TRUE(Write(*labelme, tmp / "voc", write, report));
    const double shift = offset == VocOffset::kOneBased ? 1 : 0;
    size_t compared = 0;
    for (const Sample& sample : labelme->samples) {
      const fs::path theirs_path = root / "data_dataset_voc/Annotations" / (sample.Stem() + ".xml");
      const fs::path ours_path = tmp / "voc/Annotations" / (sample.Stem() + ".xml");
      // Both read as they stand, so that the numbers in the files are compared.
      const Result<ParsedXml> theirs = ParseVocXml(ReadText(theirs_path), theirs_path, VocOffset::kZeroBased, false);
      const Result<ParsedXml> ours = ParseVocXml(ReadText(ours_path), ours_path, VocOffset::kZeroBased, false);
      ASSERT_TRUE(theirs && ours);
      EXPECT_EQ(ours->filename, theirs->filename);
      EXPECT_EQ(ours->sample.width, theirs->sample.width);
      EXPECT_EQ(ours->sample.height, theirs->sample.height);
      ASSERT_EQ(ours->sample.objects.size(), theirs->sample.objects.size()) << sample.Stem();
      for (size_t k = 0; k < ours->sample.objects.size(); ++k) {
        EXPECT_EQ(ours->class_names[k], theirs->class_names[k]);
        const Box a = std::get<Box>(ours->sample.objects[k].geometry);
        const Box b = std::get<Box>(theirs->sample.objects[k].geometry);
        EXPECT_EQ(a.x0, b.x0 + shift);
        EXPECT_EQ(a.y0, b.y0 + shift);
        EXPECT_EQ(a.x1, b.x1);
        EXPECT_EQ(a.y1, b.y1);
        ++compared;
      }
    }
    EXPECT_EQ(compared, 9u);
  }
}

// labelme's examples/instance_segmentation: labelme2coco.py wrote annotations.json; graspkit
// converts the same files to COCO (with labelme's labels.txt as --classes). Compared object
// by object: class name and the segmentation polygons exactly (one polygon per shape of a
// (label, group_id) group, in file order). Documented differences: category ids (labelme
// numbers _background_ 0, graspkit 1..N in labels.txt order without __ignore__), image ids
// and order, and bbox/area: labelme takes them from a PIL rasterisation of the polygons
// (whole pixels, outline included), graspkit from the polygons themselves (exact extent,
// shoelace area). So each bbox edge agrees to within 1 px and labelme's area is larger, by
// less than the polygon's perimeter.
TEST(LabelMeInterop, InstancesToCocoAgreeWithLabelme2coco) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const fs::path root = data / "labelme/instance_segmentation";
  ReadOptions options;
  options.class_names = *ReadClassNames(root / "labels.txt");
  Report report;
  const Result<Dataset> labelme = Read(root / "data_annotated", options, report);
  ASSERT_TRUE(labelme) << labelme.error().ToString();
  EXPECT_EQ(report.CountOf("objects labelled __ignore__ left out"), 2);
  TempDir tmp;
  WriteOptions write;
  write.format = Format::kCoco;
  write.images = ImageMode::kNone;
  ASSERT_TRUE(Write(*labelme, tmp / "coco", write, report));
  const nlohmann::json ours = nlohmann::json::parse(ReadText(tmp / "coco/annotations/instances_default.json"));
  const nlohmann::json theirs = nlohmann::json::parse(ReadText(root / "data_dataset_coco/annotations.json"));

  // Annotations per image stem, in file order, with class names for ids.
  auto by_image = [](const nlohmann::json& coco) {
    std::map<int64_t, std::string> stem, name;
    for (const auto& i : coco["images"]) stem[i["id"]] = fs::path(i["file_name"].get<std::string>()).stem().string();
    for (const auto& c : coco["categories"]) name[c["id"]] = c["name"];
    std::map<std::string, std::vector<nlohmann::json>> out;
    for (nlohmann::json a : coco["annotations"]) {
      a["class"] = name[a["category_id"]];
      out[stem[a["image_id"]]].push_back(a);
    }
    return out;
  };
  const auto a_images = by_image(ours), b_images = by_image(theirs);
  ASSERT_EQ(a_images.size(), 3u);
  size_t compared = 0;
  for (const auto& [stem, b_list] : b_images) {
    ASSERT_TRUE(a_images.count(stem)) << stem;
    const auto& a_list = a_images.at(stem);
    ASSERT_EQ(a_list.size(), b_list.size()) << stem;
    for (size_t k = 0; k < a_list.size(); ++k) {
      const nlohmann::json& a = a_list[k];
      const nlohmann::json& b = b_list[k];
      SCOPED_TRACE(stem + " annotation " + std::to_string(k));
      EXPECT_EQ(a["class"], b["class"]);
      EXPECT_EQ(a["iscrowd"], b["iscrowd"]);
      ASSERT_EQ(a["segmentation"].size(), b["segmentation"].size());
      double perimeter = 0;
      for (size_t r = 0; r < a["segmentation"].size(); ++r) {
        const auto& ring = a["segmentation"][r];
        ASSERT_EQ(ring.size(), b["segmentation"][r].size());
        for (size_t i = 0; i < ring.size(); ++i) EXPECT_EQ(ring[i].get<double>(), b["segmentation"][r][i].get<double>());
        for (size_t i = 0; i < ring.size(); i += 2) {
          const size_t j = (i + 2) % ring.size();
          perimeter += std::hypot(ring[j].get<double>() - ring[i].get<double>(),
                                  ring[j + 1].get<double>() - ring[i + 1].get<double>());
        }
      }
      for (int e = 0; e < 2; ++e) {
        const double a0 = a["bbox"][e].get<double>(), b0 = b["bbox"][e].get<double>();
        const double a1 = a0 + a["bbox"][e + 2].get<double>(), b1 = b0 + b["bbox"][e + 2].get<double>();
        EXPECT_NEAR(a0, b0, 1.0);
        EXPECT_NEAR(a1, b1, 1.0);
      }
      EXPECT_GT(b["area"].get<double>(), a["area"].get<double>());
      EXPECT_LT(b["area"].get<double>() - a["area"].get<double>(), perimeter);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12u);
}

// labelme's examples/instance_segmentation: labelme2voc.py wrote SegmentationObject and
// SegmentationClass PNGs (no Annotations). graspkit converts the same LabelMe files to VOC
// and reads labelme's folder back. Instances are numbered alike (first-seen (label,
// group_id) order; labelme also numbers its __ignore__ shapes, then blanks them, so its
// numbers have gaps) and carry the same classes. Documented difference: labelme
// rasterises with PIL, outline pixels included, graspkit by pixel centres (COCO's rule), so
// masks differ along their edges: each instance's IoU stays above 0.8 and the pixels that
// differ are fewer than the instance's perimeter in pixels... per image, well under 2 %.
TEST(LabelMeInterop, InstancesToVocSegmentationAgreeWithLabelme2voc) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const fs::path root = data / "labelme/instance_segmentation";
  ReadOptions options;
  options.class_names = *ReadClassNames(root / "labels.txt");
  Report report;
  const Result<Dataset> labelme = Read(root / "data_annotated", options, report);
  ASSERT_TRUE(labelme) << labelme.error().ToString();
  TempDir tmp;
  WriteOptions write;
  write.format = Format::kVoc;
  write.images = ImageMode::kNone;
  ASSERT_TRUE(Write(*labelme, tmp / "voc", write, report));
  const std::vector<std::string> their_names = *ReadClassNames(root / "data_dataset_voc/class_names.txt");
  const std::vector<std::string> our_names = *ReadClassNames(tmp / "voc/class_names.txt");
  // Unused classes are not written (labels.txt's "potted plant", "tv/monitor"), so graspkit
  // numbers with VOC's own 20; the classes present have the same indices and names.

  // labelme's folder read back by graspkit: the same instances, classes and order.
  const Result<Dataset> theirs_read = Read(root / "data_dataset_voc", ReadOptions{}, report);
  ASSERT_TRUE(theirs_read) << theirs_read.error().ToString();
  ASSERT_EQ(theirs_read->samples.size(), labelme->samples.size());

  size_t instances = 0;
  for (const Sample& sample : labelme->samples) {
    SCOPED_TRACE(sample.Stem());
    const cv::Mat ours = *ReadIndexedPng(tmp / "voc/SegmentationObject" / (sample.Stem() + ".png"));
    const cv::Mat theirs = *ReadIndexedPng(root / "data_dataset_voc/SegmentationObject" / (sample.Stem() + ".png"));
    const cv::Mat our_classes = *ReadIndexedPng(tmp / "voc/SegmentationClass" / (sample.Stem() + ".png"));
    const cv::Mat their_classes = *ReadIndexedPng(root / "data_dataset_voc/SegmentationClass" / (sample.Stem() + ".png"));
    ASSERT_EQ(ours.size(), theirs.size());
    std::vector<int> values;
    for (int v = 1; v < 255; ++v)
      if (cv::countNonZero(theirs == v)) values.push_back(v);
    ASSERT_EQ(values.size(), sample.objects.size());
    const Sample* read_back = nullptr;
    for (const Sample& s : theirs_read->samples)
      if (s.Stem() == sample.Stem()) read_back = &s;
    ASSERT_NE(read_back, nullptr);
    ASSERT_EQ(read_back->objects.size(), sample.objects.size());
    for (size_t k = 0; k < values.size(); ++k) {
      const cv::Mat a = ours == int(k + 1), b = theirs == values[k];
      const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
      EXPECT_GT(inter / uni, 0.8) << "instance " << k + 1;
      EXPECT_EQ(theirs_read->CategoryName(read_back->objects[k].category_id),
                labelme->CategoryName(sample.objects[k].category_id));
      ++instances;
    }
    for (int c = 1; c < 255; ++c)
      if (cv::countNonZero(their_classes == c)) {
        EXPECT_EQ(our_names.at(c), their_names.at(c));
      }
    const cv::Mat labelled = (theirs != 255) & (their_classes != 255);
    const double differ = cv::countNonZero((our_classes != their_classes) & labelled);
    EXPECT_LT(differ / cv::countNonZero(labelled), 0.02);
  }
  EXPECT_EQ(instances, 12u);
}

// cgvict/roLabelImg's demo files. Each <robndbox> (cx, cy, w, h, angle in radians,
// clockwise) has four corners p_k = centre + R(angle) o_k, o = (-w/2,-h/2), (w/2,-h/2),
// (w/2,h/2), (-w/2,h/2); the figures below were worked out from the files' numbers by hand
// (one checked digit by digit: demo.xml's second box, cos 2.434159 = -0.76013,
// sin = 0.64977). Written as DOTA, each rotated box gives the same four corners. demo4.png
// is not the image demo4.xml was drawn on (2880x1620 against <size> 1146x818): read
// leniently, the mismatch is counted.
TEST(RoLabelImgInterop, RotatedBoxCornersMatchTheHandComputation) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  ReadOptions options;
  options.lenient = true;
  Report report;
  const Result<Dataset> d = Read(data / "rolabelimg", options, report);
  ASSERT_TRUE(d) << d.error().ToString();
  EXPECT_EQ(report.CountOf("annotation sizes that disagree with their image files (the annotation's kept)"), 1);
  const std::vector<std::array<double, 8>> expected = {
      {242.4267, 189.3721, 77.2957, 206.3348, 71.5733, 150.6279, 236.7043, 133.6652},
      {312.0871, 148.2538, 217.0831, 229.4894, 193.0373, 201.3682, 288.0413, 120.1326},
      {301.8367, 244.8969, 224.4595, 250.3762, 211.3663, 65.4793, 288.7435, 60.0000},
      {351.0162, 241.8148, 305.5953, 245.8844, 294.3226, 120.0696, 339.7435, 116.0000},
      {490.5699, 67.6137, 511.0075, 111.4403, 305.9201, 207.0781, 285.4825, 163.2515},
      {689.2558, 276.2843, 455.0075, 286.4403, 451.5914, 207.6487, 685.8397, 197.4927},
      {809.6019, 683.8002, 628.5053, 784.9462, 246.5895, 101.1460, 427.6861, 0.0000},
  };
  // Each hand corner must be one of the box's corners (the canonical box may start its
  // corners elsewhere).
  auto expect_corners = [](const std::array<Point, 4>& corners, const std::array<double, 8>& hand,
                           const std::string& what) {
    for (int k = 0; k < 4; ++k) {
      double nearest = 1e9;
      for (const Point& c : corners) nearest = std::min(nearest, std::hypot(c.x - hand[2 * k], c.y - hand[2 * k + 1]));
      EXPECT_LT(nearest, 1e-4) << what << " corner " << k;
    }
  };
  size_t next = 0;
  for (const Sample& s : d->samples) {
    for (const Object& o : s.objects) {
      const RotatedBox* box = std::get_if<RotatedBox>(&o.geometry);
      if (!box) continue;
      ASSERT_LT(next, expected.size());
      expect_corners(Corners(*box), expected[next++], s.image_path);
    }
  }
  EXPECT_EQ(next, expected.size());
  // The axis-aligned boxes keep their integers (1-based VOC, as labelImg writes them).
  EXPECT_EQ(std::get<Box>(d->samples[0].objects[0].geometry), (Box{240, 51, 383, 107}));

  // Converted to DOTA, every rotated box is its four corners, unrounded.
  TempDir tmp;
  WriteOptions write;
  write.format = Format::kDota;
  write.images = ImageMode::kNone;
  ASSERT_TRUE(Write(*d, tmp / "dota", write, report));
  next = 0;
  for (const char* stem : {"demo", "demo2", "demo3", "demo4"}) {
    std::istringstream lines(ReadText(tmp / "dota/labelTxt" / (std::string(stem) + ".txt")));
    std::string line;
    while (std::getline(lines, line)) {
      std::istringstream tokens(line);
      std::array<double, 8> xy{};
      std::array<Point, 4> corners;
      for (int k = 0; k < 8; ++k) tokens >> xy[k];
      for (int k = 0; k < 4; ++k) corners[k] = Point(xy[2 * k], xy[2 * k + 1]);
      const bool axis_aligned = corners[0].y == corners[1].y && corners[1].x == corners[2].x;
      if (axis_aligned) continue;  // a <bndbox>
      ASSERT_LT(next, expected.size());
      expect_corners(corners, expected[next++], std::string(stem) + ".txt: " + line);
    }
  }
  EXPECT_EQ(next, expected.size());
}

}  // namespace
}  // namespace graspkit::formats
