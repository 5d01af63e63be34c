// SPDX-License-Identifier: MIT
// tinyxml2 helpers shared by the VOC-style readers and writers (private to formats/):
// parsing with messages that name the line, places for messages, and a lossless mapping
// between XML elements the model has no field for and JSON attributes.
//
// Element -> JSON: an element with only text becomes its trimmed text (a string); an
// element with children or XML attributes becomes an object whose keys are the child
// names (repeated children become an array), "@name" for XML attributes and "#text" for
// text beside children. JSON -> element is the inverse; numbers and booleans become
// their text, null an empty element.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "core/error.h"

namespace graspkit::formats {

// Parses `bytes` (with or without a declaration, a UTF-8 BOM, CRLF line ends) into `doc`.
Status ParseXml(tinyxml2::XMLDocument& doc, const std::string& bytes, const std::string& path);

// "annotation/object[2]/bndbox (line 25)" for messages.
std::string Place(const std::string& element_path, const tinyxml2::XMLElement* element);

// Trimmed text of `element`, "" when it has none.
std::string_view TextOf(const tinyxml2::XMLElement* element);

nlohmann::json ElementToJson(const tinyxml2::XMLElement* element);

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
