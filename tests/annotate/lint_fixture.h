// SPDX-License-Identifier: MIT
// Fixture datasets for the lint tests, written into a folder: each file carries one planted
// problem (the header comment of lint_fixture.cc lists them), so that a test can say what
// lint must find, where, and that it finds nothing else.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace graspkit::annotate::test {

namespace fs = std::filesystem;

// A roLabelImg dataset in the VOC tree (Annotations/, JPEGImages/, ImageSets/Main/) with
// 64 x 48 images and classes cup, bowl, mug (plenty) and spoon (one).
struct XmlFixture {
  fs::path root;
  std::map<std::string, std::string> xml;  // stem -> file text, to find line numbers
  // Line of the `n`-th (1-based) occurrence of `needle` in the file of `stem`.
  int Line(const std::string& stem, const std::string& needle, int n = 1) const;
};
// With `only_fixable`, the files whose problems have no safe repair are left out.
XmlFixture WriteXmlFixture(const fs::path& root, bool only_fixable = false);
// The class list file for it (cup, bowl, mug, spoon).
fs::path WriteClassList(const fs::path& file);

// A LabelMe folder with 64 x 48 images: polygon problems and a group_id over two labels.
fs::path WriteLabelMeFixture(const fs::path& root);

// DOTA (labelTxt/ + images/): a clean, b counter-clockwise quadrilateral, c NaN.
fs::path WriteDotaFixture(const fs::path& root);
// YOLO (data.yaml, images/train, labels/train): a clean, b a value of 1.2 on line 2.
fs::path WriteYoloFixture(const fs::path& root);

}  // namespace graspkit::annotate::test
