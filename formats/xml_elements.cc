// SPDX-License-Identifier: MIT
#include "formats/xml_elements.h"

#include <cmath>
#include <optional>

#include "formats/text_numbers.h"

namespace graspkit::formats {
namespace {

// Appends `element` and everything below it; returns its index.
int32_t Append(const tinyxml2::XMLElement* element, XmlElements& xml) {
  const auto index = static_cast<int32_t>(xml.elements.size());
  XmlElement& added = xml.elements.emplace_back();
  added.name = element->Name();
  const char* text = element->GetText();
  added.text = text ? Trim(text) : std::string_view();
  added.line = element->GetLineNum();
  added.first_attribute = static_cast<uint32_t>(xml.attributes.size());
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
    xml.attributes.push_back({a->Name(), a->Value()});
    ++added.attribute_count;  // `added` stays valid: children are appended after this loop
  }
  int32_t previous = -1;
  for (const tinyxml2::XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const int32_t appended = Append(child, xml);
    (previous < 0 ? xml.elements[static_cast<size_t>(index)].first_child
                  : xml.elements[static_cast<size_t>(previous)].next_sibling) = appended;
    previous = appended;
  }
  return index;
}

}  // namespace

const XmlElement* XmlElements::Child(const XmlElement& parent, std::string_view name) const {
  for (const XmlElement* child = FirstChild(parent); child; child = Next(*child))
    if (child->name == name) return child;
  return nullptr;
}

std::string_view XmlElements::Keep(std::string text) {
  kept_.push_front(std::move(text));
  return kept_.front();
}

XmlElements ElementsOf(const tinyxml2::XMLDocument& doc) {
  XmlElements xml;
  if (const tinyxml2::XMLElement* root = doc.RootElement()) Append(root, xml);
  return xml;
}

std::string XmlPath::Text() const {
  std::string text = parent_ ? parent_->Text() + "/" : std::string();
  text += name_;
  if (index_ > 0) text.append("[").append(std::to_string(index_)).append("]");
  return text;
}

std::string Place(const XmlPath& path, const XmlElement& element) {
  if (element.line <= 0) return path.Text();
  return path.Text() + " (line " + std::to_string(element.line) + ")";
}

Result<double> ChildNumber(const XmlElements& xml, const XmlElement& parent, std::string_view name,
                           const std::string& path, const XmlPath& parent_path) {
  const XmlElement* child = xml.Child(parent, name);
  if (!child) return Fail("missing <" + std::string(name) + ">", path, Place(parent_path, parent));
  if (const std::optional<double> value = ParseDouble(child->text); value && std::isfinite(*value)) return *value;
  return ParseFinite(child->text, path, Place(XmlPath(parent_path, name), *child));  // the error, with its place
}

nlohmann::json ElementToJson(const XmlElements& xml, const XmlElement& element) {
  const std::span<const XmlAttribute> attributes = xml.Attributes(element);
  if (element.first_child < 0 && attributes.empty()) return std::string(element.text);
  nlohmann::json out = nlohmann::json::object();
  for (const XmlAttribute& a : attributes) out[std::string("@").append(a.name)] = std::string(a.value);
  for (const XmlElement* child = xml.FirstChild(element); child; child = xml.Next(*child)) {
    std::string name(child->name);
    nlohmann::json value = ElementToJson(xml, *child);
    auto it = out.find(name);
    if (it == out.end()) {
      out.emplace(std::move(name), std::move(value));
    } else {
      if (!it->is_array()) *it = nlohmann::json::array({*it});  // a repeated child
      it->push_back(std::move(value));
    }
  }
  if (!element.text.empty()) out["#text"] = std::string(element.text);
  return out;
}

}  // namespace graspkit::formats
