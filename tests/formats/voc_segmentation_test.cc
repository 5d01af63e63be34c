// SPDX-License-Identifier: MIT
// VOC's SegmentationObject / SegmentationClass images: palette PNGs, masks beside boxes,
// segmentation-only folders.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/rle.h"
#include "formats/format.h"
#include "formats/indexed_png.h"
#include "formats/voc_segmentation.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

void WriteIndexed(const fs::path& path, const cv::Mat& indices) {
  Result<std::string> png = EncodeIndexedPng(indices, VocPalette());
  ASSERT_TRUE(png) << png.error().ToString();
  WriteText(path, *png);
}

std::string ReadError(const fs::path& path) {
  Report report;
  Result<Dataset> d = Read(path, ReadOptions{}, report);
  EXPECT_FALSE(d);
  return d ? "" : d.error().ToString();
}

TEST(IndexedPng, VocPaletteAndRoundTrip) {
  EXPECT_EQ(VocPalette()[1], (std::array<uint8_t, 3>{128, 0, 0}));
  EXPECT_EQ(VocPalette()[15], (std::array<uint8_t, 3>{192, 128, 128}));  // person
  EXPECT_EQ(VocPalette()[255], (std::array<uint8_t, 3>{224, 224, 192}));  // void
  TempDir dir;
  cv::Mat indices(7, 9, CV_8UC1);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) indices.at<uint8_t>(y, x) = static_cast<uint8_t>((x * 31 + y * 7) % 256);
  WriteIndexed(dir / "a.png", indices);
  Result<cv::Mat> back = ReadIndexedPng(dir / "a.png");
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(cv::countNonZero(*back != indices), 0);
  // OpenCV sees the palette's colours.
  const cv::Mat colours = cv::imread((dir / "a.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(colours.at<cv::Vec3b>(0, 1), (cv::Vec3b(VocPalette()[31][2], VocPalette()[31][1], VocPalette()[31][0])));
}

TEST(IndexedPng, ColourTruncatedAndNonPngFilesFailNamingTheFile) {
  TempDir dir;
  cv::imwrite((dir / "rgb.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_EQ(ReadIndexedPng(dir / "rgb.png").error().ToString(),
            (dir / "rgb.png").string() +
                ": cannot read the PNG: not an 8-bit palette or greyscale PNG (class or instance indices expected)");
  WriteIndexed(dir / "ok.png", cv::Mat(20, 20, CV_8UC1, cv::Scalar(3)));
  const std::string bytes = ReadText(dir / "ok.png");
  WriteText(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(ReadIndexedPng(dir / "cut.png").error().ToString(),
            (dir / "cut.png").string() + ": cannot read the PNG: the file ends early (truncated)");
  WriteText(dir / "text.png", "hello, world");
  EXPECT_EQ(ReadIndexedPng(dir / "text.png").error().ToString(), (dir / "text.png").string() + ": not a PNG file");
}

// Two polygons (one partly covering the other) and a box, written as VOC: boxes in the
// XML, the polygons' masks in SegmentationObject and SegmentationClass, read back equal.
TEST(VocSegmentation, PolygonsBecomeMasksBesideTheirBoxesAndReadBack) {
  Dataset d;
  d.categories = {{1, "cup", "", {}}, {2, "bowl", "", {}}};
  Sample s;
  s.image_path = "a.jpg";
  s.width = 40;
  s.height = 30;
  s.split = "train";
  const Polygon cup{{{{2.5, 3}, {20, 3}, {20, 18.5}, {2.5, 18.5}}}};
  const Polygon bowl{{{{15, 10}, {35, 10}, {25, 28}}}};
  for (auto [category, polygon] : {std::pair{1, cup}, std::pair{2, bowl}}) {
    Object o;
    o.category_id = category;
    o.geometry = polygon;
    s.objects.push_back(o);
  }
  Object box;
  box.category_id = 1;
  box.geometry = Box{30, 0, 39, 5};
  s.objects.push_back(box);
  d.samples.push_back(s);

  TempDir dir;
  WriteOptions write;
  write.format = Format::kVoc;
  write.images = ImageMode::kNone;
  Report report;
  ASSERT_TRUE(Write(d, dir / "voc", write, report));
  EXPECT_GT(report.CountOf("mask pixels covered by a later object (one label image in VOC)"), 0);
  const std::string xml = ReadText(dir / "voc/Annotations/a.xml");
  EXPECT_NE(xml.find("<segmented>1</segmented>"), std::string::npos) << xml;
  // The cup's box is its polygon's exact extent, 1-based.
  EXPECT_NE(xml.find("<xmin>3.5</xmin>"), std::string::npos) << xml;
  EXPECT_EQ(ReadText(dir / "voc/class_names.txt"), "_background_\ncup\nbowl\n");
  EXPECT_EQ(ReadText(dir / "voc/ImageSets/Segmentation/train.txt"), "a\n");
  EXPECT_EQ(ReadText(dir / "voc/ImageSets/Segmentation/trainval.txt"), "a\n");
  Result<cv::Mat> objects = ReadIndexedPng(dir / "voc/SegmentationObject/a.png");
  Result<cv::Mat> classes = ReadIndexedPng(dir / "voc/SegmentationClass/a.png");
  ASSERT_TRUE(objects && classes);
  EXPECT_EQ(objects->at<uint8_t>(5, 5), 1);
  EXPECT_EQ(classes->at<uint8_t>(5, 5), 1);
  EXPECT_EQ(objects->at<uint8_t>(15, 18), 2);  // the bowl covers the cup here
  EXPECT_EQ(classes->at<uint8_t>(15, 18), 2);
  EXPECT_EQ(objects->at<uint8_t>(2, 35), 0);   // boxes are not painted

  Result<Dataset> back = Read(dir / "voc", ReadOptions{}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  const std::vector<Object>& o = back->samples.at(0).objects;
  ASSERT_EQ(o.size(), 3u);
  const Mask cup_mask = rle::FromPolygon(cup, 30, 40);
  const cv::Mat cup_pixels = rle::Decode(cup_mask) & ~rle::Decode(rle::FromPolygon(bowl, 30, 40));
  EXPECT_EQ(std::get<Mask>(o[0].geometry), rle::Encode(cup_pixels));  // what the bowl leaves
  EXPECT_EQ(std::get<Mask>(o[1].geometry), rle::FromPolygon(bowl, 30, 40));
  EXPECT_EQ(*o[0].bbox, (Box{2.5, 3, 20, 18.5}));
  EXPECT_EQ(std::get<Box>(o[2].geometry), (Box{30, 0, 39, 5}));
  EXPECT_EQ(report.CountOf("VOC objects given their SegmentationObject masks"), 2);
  // Masks read from VOC write back to the same images.
  ASSERT_TRUE(Write(*back, dir / "again", write, report));
  EXPECT_EQ(ReadText(dir / "again/SegmentationObject/a.png"), ReadText(dir / "voc/SegmentationObject/a.png"));
  // Without ImageSets/Main (a segmentation release), the splits come from ImageSets/Segmentation.
  fs::remove_all(dir / "voc/ImageSets/Main");
  back = Read(dir / "voc", ReadOptions{}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(back->samples.at(0).split, "train");
}

TEST(VocSegmentation, VocClassNamesKeepVocIndices) {
  Dataset d;
  d.categories = {{1, "person", "", {}}, {2, "aeroplane", "", {}}};
  Sample s;
  s.image_path = "b.jpg";
  s.width = 10;
  s.height = 10;
  Object o;
  o.category_id = 1;
  o.geometry = Polygon{{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}};
  s.objects.push_back(o);
  d.samples.push_back(s);
  TempDir dir;
  WriteOptions write;
  write.format = Format::kVoc;
  write.images = ImageMode::kNone;
  Report report;
  ASSERT_TRUE(Write(d, dir / "voc", write, report));
  EXPECT_EQ(ReadIndexedPng(dir / "voc/SegmentationClass/b.png")->at<uint8_t>(4, 4), 15);  // VOC's person
  EXPECT_EQ(ReadText(dir / "voc/class_names.txt").substr(0, 23), "_background_\naeroplane\n");
}

// labelme2voc's layout: SegmentationObject + SegmentationClass + class_names.txt, no XML.
TEST(VocSegmentation, SegmentationOnlyFolderGivesOneObjectPerInstance) {
  TempDir dir;
  cv::Mat objects(6, 8, CV_8UC1, cv::Scalar(0)), classes(6, 8, CV_8UC1, cv::Scalar(0));
  objects(cv::Rect(0, 0, 3, 3)).setTo(1);
  classes(cv::Rect(0, 0, 3, 3)).setTo(2);
  objects(cv::Rect(4, 2, 4, 4)).setTo(3);  // numbers may have gaps (labelme's __ignore__)
  classes(cv::Rect(4, 2, 4, 4)).setTo(1);
  objects.at<uint8_t>(5, 7) = 255;  // void
  classes.at<uint8_t>(5, 7) = 255;
  WriteIndexed(dir / "seg/SegmentationObject/x.png", objects);
  WriteIndexed(dir / "seg/SegmentationClass/x.png", classes);
  WriteText(dir / "seg/class_names.txt", "_background_\nmug\nbottle\n");
  WriteText(dir / "seg/ImageSets/Segmentation/val.txt", "x\n");
  Report report;
  Result<Dataset> d = Read(dir / "seg", ReadOptions{}, report);
  ASSERT_TRUE(d) << d.error().ToString();
  ASSERT_EQ(d->samples.size(), 1u);
  const Sample& s = d->samples[0];
  EXPECT_EQ(s.image_path, "JPEGImages/x.jpg");
  EXPECT_EQ(s.width, 8);
  EXPECT_EQ(s.split, "val");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(d->CategoryName(s.objects[0].category_id), "bottle");
  EXPECT_EQ(d->CategoryName(s.objects[1].category_id), "mug");
  EXPECT_EQ(rle::Area(std::get<Mask>(s.objects[0].geometry)), 9);
  EXPECT_EQ(rle::Area(std::get<Mask>(s.objects[1].geometry)), 15);  // the void pixel is not the mug's
  EXPECT_EQ(*s.objects[1].bbox, (Box{4, 2, 8, 6}));

  // Semantic only: one object per class present.
  fs::remove_all(dir / "seg/SegmentationObject");
  d = Read(dir / "seg", ReadOptions{}, report);
  ASSERT_TRUE(d) << d.error().ToString();
  ASSERT_EQ(d->samples[0].objects.size(), 2u);
  EXPECT_EQ(d->CategoryName(d->samples[0].objects[0].category_id), "mug");
}

TEST(VocSegmentationErrors, UnnamedClassesSizeMismatchAndBrokenPngs) {
  TempDir dir;
  WriteIndexed(dir / "a/SegmentationClass/x.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)));
  WriteText(dir / "a/class_names.txt", "_background_\nmug\n");
  EXPECT_EQ(ReadError(dir / "a"), (dir / "a/SegmentationClass/x.png").string() +
                                      ": class index 7 has no name in class_names.txt (2 names)");
  WriteIndexed(dir / "b/SegmentationClass/x.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(1)));
  WriteIndexed(dir / "b/SegmentationObject/x.png", cv::Mat(5, 4, CV_8UC1, cv::Scalar(1)));
  EXPECT_EQ(ReadError(dir / "b"),
            (dir / "b/SegmentationClass/x.png").string() + ": SegmentationObject is 4x5 but SegmentationClass 4x4");
  WriteText(dir / "c/SegmentationObject/x.png", "not a png");
  EXPECT_EQ(ReadError(dir / "c"), (dir / "c/SegmentationObject/x.png").string() + ": not a PNG file");
  // In a VOC tree, the instance image must have the annotation's size.
  WriteText(dir / "d/Annotations/x.xml",
            "<annotation><filename>x.jpg</filename><size><width>4</width><height>4</height><depth>3</depth></size>"
            "<object><name>mug</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>2</xmax><ymax>2</ymax></bndbox>"
            "</object></annotation>");
  WriteIndexed(dir / "d/SegmentationObject/x.png", cv::Mat(3, 4, CV_8UC1, cv::Scalar(1)));
  EXPECT_EQ(ReadError(dir / "d"), (dir / "d/SegmentationObject/x.png").string() +
                                      ": the segmentation image is 4x3, its annotation's image 4x4");
}

}  // namespace
}  // namespace graspkit::formats
