// SPDX-License-Identifier: MIT
#include "tests/formats/xml_trees.h"

namespace graspkit::testing {

std::unique_ptr<TinyXmlElements> TinyXmlElements::Parse(const std::string& bytes) {
  auto parsed = std::make_unique<TinyXmlElements>();
  parsed->bytes = bytes;
  if (parsed->doc.Parse(parsed->bytes.data(), parsed->bytes.size()) != tinyxml2::XML_SUCCESS) return nullptr;
  if (!parsed->doc.RootElement()) return nullptr;
  parsed->elements = formats::ElementsOf(parsed->doc);
  return parsed;
}

}  // namespace graspkit::testing

namespace graspkit::formats {

void PrintTo(const XmlElements& xml, std::ostream* out) {
  for (size_t i = 0; i < xml.elements.size(); ++i) {
    const XmlElement& e = xml.elements[i];
    *out << "\n" << i << " line " << e.line << " <" << e.name;
    for (const XmlAttribute& a : xml.Attributes(e)) *out << " @" << a.name << "='" << a.value << "'";
    *out << "> '" << e.text << "' child " << e.first_child << " next " << e.next_sibling;
  }
}

}  // namespace graspkit::formats
