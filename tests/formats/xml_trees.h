// SPDX-License-Identifier: MIT
// tinyxml2's element tree of a text, to compare the fast scanner's with (formats/xml_scan.h).
#pragma once

#include <memory>
#include <ostream>
#include <string>

#include <tinyxml2.h>

#include "formats/xml_elements.h"

namespace graspkit::testing {

struct TinyXmlElements {
  std::string bytes;
  tinyxml2::XMLDocument doc;
  formats::XmlElements elements;  // views into `doc`

  // nullptr when tinyxml2 rejects `bytes` or finds no element in it.
  static std::unique_ptr<TinyXmlElements> Parse(const std::string& bytes);
};

}  // namespace graspkit::testing

namespace graspkit::formats {

// One line per element ("3 line 5 <name @a='1'> 'text'"), for gtest's messages.
void PrintTo(const XmlElements& xml, std::ostream* out);

}  // namespace graspkit::formats
