// SPDX-License-Identifier: MIT
// The planted problems, one per file:
//   roLabelImg / VOC tree (WriteXmlFixture)
//     000001 clean                          000011 duplicate object (object 2)
//     000002 image missing                  000012 no objects
//     000003 image unreadable               000013 same image bytes as 000001, other split
//     000004 label size != image size       000014 listed in train and in test
//     000005 EXIF-rotated JPEG              000015 UTF-8 byte order mark
//     000006 zero-size box (object 2)       000016 XML declaration after a blank line
//     000007 box outside the image          000017 xmin 0 (looks 0-based)
//     000008 NaN coordinate                 000018 rotated box with a side below 1 px
//     000009 class 'cupp' (not listed)      000019 declaration with an encoding
//     000010 class 'spoon', its only instance
//   LabelMe (WriteLabelMeFixture): a01 clean, a02 polygon of 2 points, a03 self-
//   intersecting polygon, a04 repeated vertex, a05 group_id over two labels, a06 polygon
//   outside the image.
//   DOTA (WriteDotaFixture): a clean, b counter-clockwise, c NaN coordinate.
//   YOLO (WriteYoloFixture): a clean, b x = 1.2 on its second line.
#include "tests/annotate/lint_fixture.h"

#include <fmt/format.h>

#include "tests/annotate/fixture_images.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate::test {
namespace {

using testing::WriteText;

struct XmlObject {
  std::string name;
  std::string geometry;  // "bndbox" inner values xmin,ymin,xmax,ymax or "robndbox" cx,cy,w,h,angle
  std::vector<std::string> values;
};

XmlObject Box(const std::string& name, int x0, int y0, int x1, int y1) {
  return {name, "bndbox", {std::to_string(x0), std::to_string(y0), std::to_string(x1), std::to_string(y1)}};
}

std::string Annotation(const std::string& stem, int width, int height, const std::vector<XmlObject>& objects) {
  std::string xml = "<annotation verified=\"yes\">\n  <folder>JPEGImages</folder>\n";
  xml += fmt::format("  <filename>{}.jpg</filename>\n", stem);
  xml += fmt::format("  <size>\n    <width>{}</width>\n    <height>{}</height>\n    <depth>3</depth>\n  </size>\n", width,
                     height);
  xml += "  <segmented>0</segmented>\n";
  for (const XmlObject& o : objects) {
    xml += "  <object>\n";
    xml += fmt::format("    <type>{}</type>\n    <name>{}</name>\n", o.geometry, o.name);
    xml += "    <pose>Unspecified</pose>\n    <truncated>0</truncated>\n    <difficult>0</difficult>\n";
    static const std::vector<std::string> kBox = {"xmin", "ymin", "xmax", "ymax"};
    static const std::vector<std::string> kRotated = {"cx", "cy", "w", "h", "angle"};
    const auto& keys = o.geometry == "bndbox" ? kBox : kRotated;
    xml += "    <" + o.geometry + ">\n";
    for (size_t i = 0; i < keys.size(); ++i) xml += fmt::format("      <{0}>{1}</{0}>\n", keys[i], o.values[i]);
    xml += "    </" + o.geometry + ">\n  </object>\n";
  }
  return xml + "</annotation>\n";
}

std::vector<XmlObject> Three() { return {Box("cup", 5, 5, 20, 20), Box("bowl", 25, 5, 40, 20), Box("mug", 45, 5, 60, 20)}; }

}  // namespace

int XmlFixture::Line(const std::string& stem, const std::string& needle, int n) const {
  const std::string& text = xml.at(stem);
  size_t at = std::string::npos;
  for (int i = 0; i < n; ++i) at = text.find(needle, at == std::string::npos ? 0 : at + 1);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

XmlFixture WriteXmlFixture(const fs::path& root, bool only_fixable) {
  XmlFixture f;
  f.root = root;
  struct File {
    std::string stem;
    std::vector<XmlObject> objects;
    bool fixable = true;
    int label_width = 64, label_height = 48;
    std::string image = {};   // "" = a distinct JPEG; "none", "garbage", "exif", "same:<stem>"
    std::string prefix = {};  // bytes before <annotation>
  };
  const std::vector<File> files = {
      {"000001", Three()},
      {"000002", Three(), false, 64, 48, "none"},
      {"000003", Three(), false, 64, 48, "garbage"},
      {"000004", Three(), false, 640, 480},
      {"000005", Three(), false, 64, 48, "exif"},
      {"000006", {Box("cup", 5, 5, 20, 20), Box("cup", 30, 5, 28, 20), Box("bowl", 25, 25, 40, 40)}},
      {"000007", {Box("cup", 5, 5, 20, 20), Box("mug", 45, 5, 70, 20)}},
      {"000008", {{"bowl", "bndbox", {"nan", "5", "20", "20"}}, Box("mug", 25, 5, 40, 20)}},
      {"000009", {Box("cupp", 5, 5, 20, 20), Box("bowl", 25, 5, 40, 20)}, false},
      {"000010", {Box("spoon", 5, 5, 20, 20), Box("cup", 25, 5, 40, 20)}, false},
      {"000011", {Box("cup", 5, 5, 20, 20), Box("cup", 5, 5, 20, 20), Box("mug", 25, 25, 40, 40)}},
      {"000012", {}, false},
      {"000013", {Box("cup", 5, 5, 20, 20), Box("bowl", 25, 5, 40, 20)}, false, 64, 48, "same:000001"},
      {"000014", {Box("mug", 5, 5, 20, 20)}, false},
      {"000015", {Box("cup", 5, 5, 20, 20)}, true, 64, 48, "", "\xEF\xBB\xBF"},
      {"000016", {Box("bowl", 5, 5, 20, 20)}, true, 64, 48, "", "\n<?xml version=\"1.0\"?>\n"},
      {"000017", {Box("mug", 0, 5, 20, 20)}},
      {"000018", {{"cup", "robndbox", {"30", "20", "12", "0.5", "0.3"}}, Box("mug", 40, 5, 60, 20)}},
      {"000019", {Box("mug", 5, 5, 20, 20)}, true, 64, 48, "", "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"},
  };
  std::string train, test;
  for (size_t i = 0; i < files.size(); ++i) {
    const File& file = files[i];
    if (only_fixable && !file.fixable) continue;
    const std::string xml = file.prefix + Annotation(file.stem, file.label_width, file.label_height, file.objects);
    f.xml[file.stem] = xml;
    WriteText(root / "Annotations" / (file.stem + ".xml"), xml);
    const fs::path image = root / "JPEGImages" / (file.stem + ".jpg");
    if (file.image.empty()) WriteText(image, EncodedImage(".jpg", 64, 48, 3, static_cast<int>(7 * i)));
    else if (file.image == "garbage") WriteText(image, "this is not an image");
    else if (file.image == "exif") WriteText(image, WithExifOrientation(EncodedImage(".jpg", 64, 48, 3, 99), 6, true));
    else if (file.image.rfind("same:", 0) == 0) WriteText(image, EncodedImage(".jpg", 64, 48, 3, 0));
    (file.stem == "000013" ? test : train) += file.stem + "\n";
    if (file.stem == "000014") test += file.stem + "\n";
  }
  WriteText(root / "ImageSets" / "Main" / "train.txt", train);
  if (!only_fixable) WriteText(root / "ImageSets" / "Main" / "test.txt", test);
  return f;
}

fs::path WriteClassList(const fs::path& file) {
  WriteText(file, "cup\nbowl\nmug\nspoon\n");
  return file;
}

fs::path WriteLabelMeFixture(const fs::path& root) {
  auto shape = [](const std::string& label, const std::string& points, const std::string& group = "null",
                  const std::string& type = "polygon") {
    return fmt::format(R"({{"label": "{}", "points": {}, "group_id": {}, "shape_type": "{}", "flags": {{}}}})", label,
                       points, group, type);
  };
  const std::vector<std::pair<std::string, std::vector<std::string>>> files = {
      {"a01", {shape("cup", "[[5, 5], [20, 5], [12, 20]]"), shape("bowl", "[[25, 5], [40, 20]]", "null", "rectangle")}},
      {"a02", {shape("cup", "[[5, 5], [20, 5], [12, 20]]"), shape("bowl", "[[25, 5], [40, 20]]")}},
      {"a03", {shape("cup", "[[5, 5], [20, 20], [20, 5], [5, 20]]")}},
      {"a04", {shape("mug", "[[5, 5], [20, 5], [20, 5], [12, 20]]")}},
      {"a05", {shape("cup", "[[5, 5], [20, 5], [12, 20]]", "1"), shape("bowl", "[[25, 5], [40, 5], [32, 20]]", "1")}},
      {"a06", {shape("mug", "[[45, 5], [70, 5], [50, 20]]")}},
  };
  for (size_t i = 0; i < files.size(); ++i) {
    std::string shapes;
    for (const std::string& s : files[i].second) shapes += (shapes.empty() ? "" : ",\n    ") + s;
    WriteText(root / (files[i].first + ".json"),
              fmt::format(R"({{
  "version": "5.2.1",
  "flags": {{}},
  "shapes": [
    {}
  ],
  "imagePath": "{}.jpg",
  "imageData": null,
  "imageHeight": 48,
  "imageWidth": 64
}}
)",
                          shapes, files[i].first));
    WriteText(root / (files[i].first + ".jpg"), EncodedImage(".jpg", 64, 48, 3, static_cast<int>(11 * i)));
  }
  return root;
}

fs::path WriteDotaFixture(const fs::path& root) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"a", "imagesource:GoogleEarth\ngsd:0.5\n5 5 30 5 30 20 5 20 plane 0\n35 5 60 5 60 20 35 20 ship 0\n"},
      {"b", "5 5 5 20 30 20 30 5 ship 0\n"},
      {"c", "35 5 60 5 60 20 35 20 plane 0\n5 5 30 5 30 nan 5 20 plane 0\n"},
  };
  for (size_t i = 0; i < files.size(); ++i) {
    WriteText(root / "labelTxt" / (files[i].first + ".txt"), files[i].second);
    WriteText(root / "images" / (files[i].first + ".png"), EncodedImage(".png", 64, 48, 3, static_cast<int>(5 * i)));
  }
  return root;
}

fs::path WriteYoloFixture(const fs::path& root) {
  WriteText(root / "data.yaml", "path: .\ntrain: images/train\nnames:\n  0: cup\n  1: bowl\n");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"a", "0 0.5 0.5 0.2 0.2\n1 0.3 0.3 0.1 0.1\n"},
      {"b", "0 0.5 0.5 0.2 0.2\n1 1.2 0.3 0.1 0.1\n"},
  };
  for (size_t i = 0; i < files.size(); ++i) {
    WriteText(root / "labels" / "train" / (files[i].first + ".txt"), files[i].second);
    WriteText(root / "images" / "train" / (files[i].first + ".jpg"), EncodedImage(".jpg", 64, 48, 3, static_cast<int>(9 * i)));
  }
  return root;
}

}  // namespace graspkit::annotate::test
