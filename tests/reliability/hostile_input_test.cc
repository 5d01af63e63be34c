// SPDX-License-Identifier: MIT
// Hostile input through the real binary (docs/reliability.md): names from labels never put
// a file outside the destination; XML entities are not expanded; deep JSON, huge numbers,
// keys given twice, invalid UTF-8 and image bombs get a clear message.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <zlib.h>

#include "tests/kit/test_kit.h"

namespace graspkit::testing {
namespace {

// Every file below `root` that is not below one of `allowed`.
std::vector<std::string> FilesOutside(const fs::path& root, const std::vector<fs::path>& allowed) {
  std::vector<std::string> outside;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_directory()) continue;
    bool inside = false;
    for (const fs::path& a : allowed) {
      const std::string prefix = a.string();
      inside |= entry.path().string().compare(0, prefix.size(), prefix) == 0;
    }
    if (!inside) outside.push_back(entry.path().string());
  }
  return outside;
}

std::string CocoWithFileNames(const std::vector<std::string>& names) {
  std::string images, annotations;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      images += ",";
      annotations += ",";
    }
    images += fmt::format(R"({{"id": {}, "file_name": "{}", "width": 64, "height": 48}})", i + 1, names[i]);
    annotations += fmt::format(
        R"({{"id": {}, "image_id": {}, "category_id": 1, "bbox": [1, 2, 10, 12], "area": 120, "iscrowd": 0}})", i + 1,
        i + 1);
  }
  return fmt::format(R"({{"images": [{}], "categories": [{{"id": 1, "name": "cup"}}], "annotations": [{}]}})", images,
                     annotations);
}

TEST(NamesFromLabels, NeverLeaveTheDestination) {
  TempDir tmp;
  // (tmp/a/b/c/in/annotations: deep enough that ../../../ would still be inside tmp)
  const fs::path in = tmp / "a" / "b" / "c" / "in";
  WriteText(in / "annotations" / "instances_default.json",
            CocoWithFileNames({"../../../evil1.jpg", "/tmp/absolute.jpg", R"(C:\\Users\\x\\win.jpg)",
                               "sub/../../up.jpg", R"(..\\..\\back.jpg)"}));
  for (const std::string to : {"voc", "labelme", "yolo", "dota", "coco", "cornell", "boxlist"}) {
    const fs::path out = tmp / "a" / "b" / "c" / ("out-" + to);
    const auto r = RunGraspkit({"convert", in.string(), out.string(), "--to", to, "--images", "none", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << to << ": " << r.err;
    EXPECT_EQ(FilesOutside(tmp.path(), {tmp / "a" / "b" / "c"}), std::vector<std::string>{}) << to;
  }
  EXPECT_TRUE(fs::exists(tmp / "a/b/c/out-voc/Annotations/win.xml")) << "the Windows path's name";
  EXPECT_TRUE(fs::exists(tmp / "a/b/c/out-voc/Annotations/back.xml"));
  EXPECT_FALSE(fs::exists("/tmp/absolute.xml"));
}

TEST(NamesFromLabels, WindowsImagePathWithEmbeddedImageIsPlacedInside) {
  TempDir tmp;
  // A LabelMe file from Windows: imagePath with backslashes and "..", the image embedded.
  const std::string png_base64 =
      "iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAIAAAD91JpzAAAAFklEQVR4nGP8z8DAwMDAxMDAwMDAAAANHQEDK+mmyAAAAABJRU5ErkJggg==";
  WriteText(tmp / "in" / "x.json", R"({"version": "5.2.1", "flags": {}, "shapes": [{"label": "cup",
    "points": [[0, 0], [1, 1]], "group_id": null, "shape_type": "rectangle", "flags": {}}],
    "imagePath": "..\\..\\..\\images\\evil.png", "imageData": ")" + png_base64 +
                                         R"(", "imageHeight": 2, "imageWidth": 2})");
  const fs::path out = tmp / "out";
  const auto r = RunGraspkit({"convert", (tmp / "in").string(), out.string(), "--to", "voc", "--images", "copy"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(FilesOutside(tmp.path(), {tmp / "in", out, tmp / "out.graspkit.json"}), std::vector<std::string>{});
  EXPECT_TRUE(fs::exists(out / "JPEGImages" / "evil.png"));
}

// Refused: exit 1, the message, nothing written.
void ExpectRefused(const std::vector<std::string>& args, const fs::path& out, const std::string& message) {
  const auto r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(NamesFromLabels, NulBytesAndCaseCollisionsAreRefused) {
  TempDir tmp;
  WriteText(tmp / "nul.json", CocoWithFileNames({"a.jpg", R"(n\u0000ul.jpg)"}));
  ExpectRefused({"convert", (tmp / "nul.json").string(), (tmp / "out").string(), "--to", "voc", "--images", "none"},
                tmp / "out", "sample 2 ('n\\x00ul.jpg') cannot be written under its image's name: it contains a NUL byte");
  WriteText(tmp / "case.json", CocoWithFileNames({"x/Cup.jpg", "y/cup.jpg"}));
  ExpectRefused({"convert", (tmp / "case.json").string(), (tmp / "out").string(), "--to", "labelme", "--images",
                 "none"},
                tmp / "out", "samples 'x/Cup.jpg' and 'y/cup.jpg' would be written as 'Cup' and 'cup', one file on "
                             "case-insensitive file systems (use --six-digit-names)");
  // --six-digit-names is the way out.
  const auto r = RunGraspkit({"convert", (tmp / "case.json").string(), (tmp / "out").string(), "--to", "labelme",
                              "--images", "none", "--six-digit-names"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(NamesFromLabels, SplitNamesThatAreNotFolderNamesAreRefused) {
  TempDir tmp;
  WriteText(tmp / "in" / "x.json", R"({"version": "5.2.1", "flags": {}, "split": "../../escape", "shapes": [],
    "imagePath": "x.jpg", "imageData": null, "imageHeight": 2, "imageWidth": 2})");
  ExpectRefused({"convert", (tmp / "in").string(), (tmp / "out").string(), "--to", "yolo", "--images", "none"},
                tmp / "out", "x.json:$.split: split '../../escape' cannot be a folder name: it contains '/'");
  fs::create_directories(tmp / "yolo" / "images" / "train");
  WriteText(tmp / "yolo" / "data.yaml", "train: images/train\n../../escape: images/train\nnames: [cup]\n");
  ExpectRefused({"convert", (tmp / "yolo" / "data.yaml").string(), (tmp / "out").string(), "--to", "coco"},
                tmp / "out", "'../../escape' names images but cannot be a split (a folder name): it contains '/'");
}

TEST(XmlEntities, AreNotExpanded) {
  TempDir tmp;
  // A billion laughs: ten levels of ten references each.
  std::string doctype = "<!DOCTYPE annotation [\n<!ENTITY lol \"lol\">\n";
  for (int level = 1; level <= 9; ++level) {
    doctype += "<!ENTITY lol" + std::to_string(level) + " \"";
    for (int k = 0; k < 10; ++k) doctype += "&lol" + (level == 1 ? std::string() : std::to_string(level - 1)) + ";";
    doctype += "\">\n";
  }
  doctype += "]>\n";
  WriteText(tmp / "in" / "Annotations" / "a.xml",
            "<?xml version=\"1.0\"?>\n" + doctype +
                "<annotation><filename>a.jpg</filename><size><width>8</width><height>6</height><depth>3</depth></size>"
                "<object><name>&lol9;</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>4</xmax><ymax>4</ymax></bndbox>"
                "</object></annotation>\n");
  const auto r = RunGraspkit({"convert", (tmp / "in").string(), (tmp / "out").string(), "--to", "coco", "--images",
                              "none", "--from", "voc"});
  // Read or refused, but never expanded: no class name of 3,000,000,000 characters.
  if (r.exit_code == 0) {
    const std::string coco = ReadText(tmp / "out" / "annotations" / "instances_default.json");
    EXPECT_LT(coco.size(), 10000u);
    EXPECT_NE(coco.find(R"("name":"&lol9;")"), std::string::npos) << "the reference kept as text";
  } else {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("a.xml"), std::string::npos) << r.err;
  }
}

TEST(Json, DeepNestingHugeNumbersDuplicateKeysAndBadUtf8GetClearErrors) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  WriteText(tmp / "deep.json", R"({"images": )" + deep + "}");
  ExpectRefused({"convert", (tmp / "deep.json").string(), out.string(), "--to", "voc", "--from", "coco"}, out,
                "deep.json");
  WriteText(tmp / "labelme" / "deep.json", R"({"shapes": )" + deep + "}");
  ExpectRefused({"convert", (tmp / "labelme").string(), out.string(), "--to", "voc", "--from", "labelme"}, out,
                "deep.json");
  WriteText(tmp / "huge.json", CocoWithFileNames({"a.jpg"}).replace(
                                   CocoWithFileNames({"a.jpg"}).find("[1, 2, 10, 12]"), 14, "[1e999, 2, 10, 12]"));
  ExpectRefused({"convert", (tmp / "huge.json").string(), out.string(), "--to", "voc", "--images", "none"}, out,
                "huge.json");
  // A key given twice: parsers keep the first or the last; graspkit refuses it.
  std::string twice = CocoWithFileNames({"a.jpg"});
  twice.insert(twice.size() - 1, R"(, "images": [])");
  WriteText(tmp / "twice.json", twice);
  ExpectRefused({"convert", (tmp / "twice.json").string(), out.string(), "--to", "voc", "--images", "none"}, out,
                "twice.json:$.images: a key given twice in one object");
  WriteText(tmp / "labelme-twice" / "x.json", R"({"version": "5.2.1", "flags": {}, "shapes": [{"label": "cup",
    "points": [[0, 0], [1, 1]], "group_id": null, "shape_type": "rectangle", "flags": {}}], "shapes": [],
    "imagePath": "x.jpg", "imageData": null, "imageHeight": 2, "imageWidth": 2})");
  ExpectRefused({"convert", (tmp / "labelme-twice").string(), out.string(), "--to", "voc", "--images", "none"}, out,
                "x.json:$.shapes: a key given twice in one object");
  WriteText(tmp / "utf8.json", CocoWithFileNames({"caf\xC3\x28.jpg"}));
  ExpectRefused({"convert", (tmp / "utf8.json").string(), out.string(), "--to", "voc", "--images", "none"}, out,
                "utf8.json");
}

// A PNG whose header claims width x height, with a tiny compressed body.
std::string PngClaiming(uint32_t width, uint32_t height) {
  auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    return be32(static_cast<uint32_t>(data.size())) + body +
           be32(static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
  };
  std::string ihdr = be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5);
  std::string zeros(1000, '\0');
  uLongf size = compressBound(zeros.size());
  std::string idat(size, '\0');
  compress(reinterpret_cast<Bytef*>(idat.data()), &size, reinterpret_cast<const Bytef*>(zeros.data()), zeros.size());
  idat.resize(size);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", idat) + chunk("IEND", "");
}

TEST(ImageBombs, AreRefusedFromTheirHeaderNamingTheLimit) {
  TempDir tmp;
  WriteText(tmp / "in" / "bomb.png", PngClaiming(100000, 100000));
  WriteText(tmp / "in" / "bomb.json", R"({"version": "5.2.1", "flags": {}, "shapes": [{"label": "cup",
    "points": [[1, 1], [5, 5]], "group_id": null, "shape_type": "rectangle", "flags": {}}],
    "imagePath": "bomb.png", "imageData": null, "imageHeight": 100000, "imageWidth": 100000})");
  const fs::path out = tmp / "out";
  ExpectRefused({"augment", (tmp / "in").string(), out.string(), "--config",
                 (SourceDir() / "samples" / "sorting_paper.yaml").string(), "--quiet"},
                out, "bomb.png: cannot decode the image: the image is larger than the limit of 1073741824 pixels "
                     "(GRASPKIT_MAX_IMAGE_PIXELS raises it)");
  // Bytes OpenCV could decode but graspkit does not read (an OpenEXR header) are refused
  // unread: OpenEXR's header reader spent seconds and gigabytes on fuzzed ones.
  WriteText(tmp / "exr" / "a.png", std::string("\x76\x2f\x31\x01\x02\x00\x00\x00", 8) + std::string(80, '\xff'));
  WriteText(tmp / "exr" / "a.json", R"({"version": "5.2.1", "flags": {}, "shapes": [],
    "imagePath": "a.png", "imageData": null, "imageHeight": 2, "imageWidth": 2})");
  ExpectRefused({"augment", (tmp / "exr").string(), out.string(), "--config",
                 (SourceDir() / "samples" / "sorting_paper.yaml").string(), "--quiet"},
                out, "a.png: cannot read the image: not a JPEG, PNG, BMP, TIFF or WebP file");
}

}  // namespace
}  // namespace graspkit::testing
