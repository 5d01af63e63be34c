// SPDX-License-Identifier: MIT
#include "formats/xml_tree.h"

#include <cctype>

#include "formats/text_numbers.h"

namespace graspkit::formats {
namespace {

using tinyxml2::XMLElement;

const char* Describe(tinyxml2::XMLError error) {
  switch (error) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "no XML element in the file";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: return "closing tag does not match the open element";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: return "element not closed or malformed";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: return "malformed attribute";
    case tinyxml2::XML_ERROR_PARSING_TEXT: return "malformed text";
    case tinyxml2::XML_ERROR_PARSING_CDATA: return "malformed CDATA section";
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "malformed comment";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: return "malformed declaration";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: return "malformed markup";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED: return "elements nested too deeply";
    default: return "not well-formed";
  }
}

bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
}

std::string ScalarText(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<int64_t>());
  if (value.is_number_unsigned()) return std::to_string(value.get<uint64_t>());
  if (value.is_number_float()) return FormatNumber(value.get<double>());
  return "";  // null
}

}  // namespace

Status ParseXml(tinyxml2::XMLDocument& doc, const std::string& bytes, const std::string& path) {
  const tinyxml2::XMLError error = doc.Parse(bytes.data(), bytes.size());
  if (error == tinyxml2::XML_SUCCESS) {
    if (doc.RootElement()) return {};
    return Fail(std::string("malformed XML: ") + Describe(tinyxml2::XML_ERROR_EMPTY_DOCUMENT), path);  // only comments
  }
  std::string where;
  if (doc.ErrorLineNum() > 0) where = "line " + std::to_string(doc.ErrorLineNum());
  // A file cut short (a killed writer) is the common case: say so.
  const size_t open = bytes.find('<', bytes.find("?>") == std::string::npos ? 0 : bytes.find("?>") + 2);
  if (error != tinyxml2::XML_ERROR_EMPTY_DOCUMENT && open != std::string::npos) {
    size_t name_end = open + 1;
    while (name_end < bytes.size() && IsNameChar(bytes[name_end])) ++name_end;
    const std::string root = bytes.substr(open + 1, name_end - open - 1);
    if (!root.empty() && bytes.find("</" + root, name_end) == std::string::npos)
      return Fail("malformed XML: the file ends before </" + root + "> (truncated?)", path, where);
  }
  return Fail(std::string("malformed XML: ") + Describe(error), path, where);
}

bool IsXmlName(const std::string& name) {
  if (name.empty() || !IsNameStart(name[0])) return false;
  for (char c : name)
    if (!IsNameChar(c)) return false;
  return !(name.size() >= 3 && std::tolower(static_cast<unsigned char>(name[0])) == 'x' &&
           std::tolower(static_cast<unsigned char>(name[1])) == 'm' &&
           std::tolower(static_cast<unsigned char>(name[2])) == 'l');
}

bool AppendJson(XMLElement* parent, const std::string& name, const nlohmann::json& value) {
  if (!IsXmlName(name)) return false;
  if (value.is_array()) {
    for (const nlohmann::json& item : value)
      if (item.is_array()) return false;
    bool ok = true;
    for (const nlohmann::json& item : value) ok = AppendJson(parent, name, item) && ok;
    return ok;
  }
  XMLElement* element = parent->InsertNewChildElement(name.c_str());
  if (!value.is_object()) {
    if (!value.is_null()) element->SetText(ScalarText(value).c_str());
    return true;
  }
  bool ok = true;
  for (const auto& [key, item] : value.items()) {
    if (key.size() > 1 && key[0] == '@' && IsXmlName(key.substr(1)) && !item.is_structured()) {
      element->SetAttribute(key.substr(1).c_str(), ScalarText(item).c_str());
    } else if (key == "#text" && !item.is_structured()) {
      element->SetText(ScalarText(item).c_str());
    } else {
      ok = AppendJson(element, key, item) && ok;
    }
  }
  return ok;
}

XMLElement* AppendText(XMLElement* parent, const char* name, const std::string& text) {
  XMLElement* element = parent->InsertNewChildElement(name);
  element->SetText(text.c_str());
  return element;
}

std::string PrintXml(const tinyxml2::XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<size_t>(printer.CStrSize() - 1));
}

}  // namespace graspkit::formats
