// SPDX-License-Identifier: MIT
// The per-format halves of ReadForLint (annotate/lint_source.h), private to annotate/.
#pragma once

#include <filesystem>

#include "annotate/lint_source.h"

namespace graspkit::annotate {

// VOC and roLabelImg XML: <root>/Annotations/*.xml with JPEGImages/ and ImageSets/Main/,
// a flat folder of XML files beside their images, or one XML file (the layouts of
// formats/voc_layout.h), each file parsed by formats::ParseVocXml.
Result<LintSource> ReadXmlForLint(const std::filesystem::path& path, formats::Format format, formats::VocOffset offset);

// LabelMe JSON: a folder of .json files or one file, each parsed by formats::ParseLabelMe.
Result<LintSource> ReadLabelMeForLint(const std::filesystem::path& path);

}  // namespace graspkit::annotate
