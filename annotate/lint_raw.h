// SPDX-License-Identifier: MIT
// Byte-level traps in label files that the formats' readers accept but other tools
// reject: what lint sees in the raw bytes before the file is parsed.
#pragma once

#include <string>
#include <vector>

#include "annotate/lint_finding.h"

namespace graspkit::annotate {

// XML prologue of a VOC or roLabelImg file: a UTF-8 byte order mark (Python's
// ElementTree and lxml reject it in text), a UTF-16 one, an XML declaration that is not at
// the very start (invalid XML: expat, lxml and ElementTree reject the file), and a
// declaration naming an encoding (lxml's etree.fromstring on a str, as TensorFlow's
// create_pascal_tf_record reads VOC, rejects it). `file` is the name findings report.
void CheckXmlPrologue(const std::string& bytes, const std::string& file, std::vector<Finding>& out);

}  // namespace graspkit::annotate
