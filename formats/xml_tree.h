// SPDX-License-Identifier: MIT
// tinyxml2 helpers shared by the VOC-style readers and writers (private to formats/):
// parsing with messages that name the line, and writing JSON attributes back as the
// XML elements they came from (formats/xml_elements.h reads them).
//
// JSON -> element: the inverse of ElementToJson (formats/xml_elements.h): an object's
// keys become child elements, "@name" XML attributes and "#text" the text; an array
// repeats the element; numbers and booleans become their text, null an empty element.
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "core/error.h"

namespace graspkit::formats {

// Parses `bytes` (with or without a declaration, a UTF-8 BOM, CRLF line ends) into `doc`;
// fails also when the document has no element.
Status ParseXml(tinyxml2::XMLDocument& doc, const std::string& bytes, const std::string& path);

// Whether `name` can be an XML element name (letters, digits, '_', '-', '.'; starting
// with a letter or '_'; no ':' so that private hints never reach XML).
bool IsXmlName(const std::string& name);

// Appends <name> built from `value` to `parent`; false (nothing appended) when `value`
// holds something XML cannot (a key that is not an element name, nested arrays).
bool AppendJson(tinyxml2::XMLElement* parent, const std::string& name, const nlohmann::json& value);

// Appends <name>text</name>.
tinyxml2::XMLElement* AppendText(tinyxml2::XMLElement* parent, const char* name, const std::string& text);

// The document as indented text.
std::string PrintXml(const tinyxml2::XMLDocument& doc);

}  // namespace graspkit::formats
