// SPDX-License-Identifier: MIT
// A zero-copy scanner for the plain XML that labelling tools write (labelImg, roLabelImg,
// the VOC devkit, graspkit itself), several times faster than building a tinyxml2
// document (private to formats/).
//
// It reads: an optional UTF-8 BOM, <?xml ...?> declarations before anything else,
// comments, one root element, elements with XML attributes, text, CDATA, the five named
// entities and numeric character references, LF or CRLF line ends. Anything else (a
// DOCTYPE, processing instructions, other entities, lone CR, NUL, vertical tab or form
// feed, non-ASCII names, nesting deeper than 64, text or a second element after the
// root) and every malformed input make it give up: the caller then parses with tinyxml2,
// whose messages name the error and its line. Where it does not give up, the tree is
// the one ElementsOf (formats/xml_elements.h) builds from tinyxml2's document.
#pragma once

#include <optional>
#include <string_view>

#include "formats/xml_elements.h"

namespace graspkit::formats {

// The elements of `bytes`, which must outlive the result; nullopt when the scanner gives up.
std::optional<XmlElements> ScanXml(std::string_view bytes);

}  // namespace graspkit::formats
