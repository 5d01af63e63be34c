// SPDX-License-Identifier: MIT
#include "annotate/lint_raw.h"

#include <algorithm>
#include <cctype>
#include <regex>

#include <fmt/format.h>

namespace graspkit::annotate {

void CheckXmlPrologue(const std::string& bytes, const std::string& file, std::vector<Finding>& out) {
  auto add = [&](Severity severity, const char* code, std::string where, std::string message, bool fixable) {
    out.push_back(Finding{severity, code, file, std::move(where), std::move(message), fixable});
  };
  size_t start = 0;
  if (bytes.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    add(Severity::kWarning, "xml-bom", "byte 1",
        "UTF-8 byte order mark before the XML: readers that parse text (Python's ElementTree, lxml on a str) reject it",
        true);
    start = 3;
  } else if (bytes.compare(0, 2, "\xFF\xFE") == 0 || bytes.compare(0, 2, "\xFE\xFF") == 0) {
    add(Severity::kError, "xml-encoding", "byte 1", "UTF-16 byte order mark: the file is UTF-16, VOC tools read UTF-8",
        false);
    return;
  }
  const size_t declaration = bytes.find("<?xml", start);
  if (declaration == std::string::npos) return;
  const bool only_space_before =
      std::all_of(bytes.begin() + static_cast<long>(start), bytes.begin() + static_cast<long>(declaration),
                  [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  if (!only_space_before) return;  // a processing instruction later in the file: not a prologue
  const int line = 1 + static_cast<int>(std::count(bytes.begin(), bytes.begin() + static_cast<long>(declaration), '\n'));
  const std::string where = "line " + std::to_string(line);
  if (declaration > start) {
    add(Severity::kError, "xml-declaration", where,
        fmt::format("XML declaration after {} bytes of white space: XML allows it only at the very start, so expat, "
                    "lxml and ElementTree reject the file",
                    declaration - start),
        true);
    return;
  }
  const size_t end = bytes.find("?>", declaration);
  const std::string text = bytes.substr(declaration, end == std::string::npos ? 200 : end - declaration);
  static const std::regex kEncoding(R"(encoding\s*=\s*["']([^"']*)["'])");
  std::smatch m;
  if (std::regex_search(text, m, kEncoding))
    add(Severity::kWarning, "xml-declaration", where,
        "XML declaration with encoding=\"" + m[1].str() +
            "\": lxml's etree.fromstring on a str (how TensorFlow's create_pascal_tf_record reads VOC) rejects it",
        true);
}

}  // namespace graspkit::annotate
