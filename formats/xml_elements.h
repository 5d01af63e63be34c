// SPDX-License-Identifier: MIT
// A read-only tree of the elements of one XML file, as the VOC-style readers use it
// (private to formats/): names, XML attributes, trimmed text and line of each element.
// Built by ScanXml (formats/xml_scan.h) for the plain XML labelling tools write, or from
// a tinyxml2 document for everything else; both give the same tree for the same bytes.
//
// Views point into the parsed bytes (or the tinyxml2 document, or the tree's own store
// of decoded text), which must outlive the tree.
#pragma once

#include <cstdint>
#include <forward_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "core/error.h"

namespace graspkit::formats {

struct XmlAttribute {
  std::string_view name;
  std::string_view value;  // entities decoded, line ends normalised to '\n'
  bool operator==(const XmlAttribute&) const = default;
};

struct XmlElement {
  std::string_view name;
  // tinyxml2's GetText, trimmed: the first child that is not a comment, when it is text
  // or CDATA; "" when there is none.
  std::string_view text;
  int line = 0;                // of the element's '<', from 1
  int32_t first_child = -1;    // index into XmlElements::elements; -1 = none
  int32_t next_sibling = -1;
  uint32_t first_attribute = 0;
  uint32_t attribute_count = 0;
  bool operator==(const XmlElement&) const = default;
};

class XmlElements {
 public:
  // Elements in document order: [0] is the root. Filled by the builders only.
  std::vector<XmlElement> elements;
  std::vector<XmlAttribute> attributes;

  const XmlElement& Root() const { return elements.front(); }
  const XmlElement* FirstChild(const XmlElement& parent) const { return At(parent.first_child); }
  const XmlElement* Next(const XmlElement& element) const { return At(element.next_sibling); }
  // The first child named `name`; nullptr when none.
  const XmlElement* Child(const XmlElement& parent, std::string_view name) const;
  std::span<const XmlAttribute> Attributes(const XmlElement& element) const {
    return {attributes.data() + element.first_attribute, element.attribute_count};
  }
  // Keeps `text` (decoded from the bytes) alive as long as the tree; returns a view of it.
  std::string_view Keep(std::string text);

  // Same elements and attributes (not the same storage).
  bool operator==(const XmlElements& other) const {
    return elements == other.elements && attributes == other.attributes;
  }

 private:
  const XmlElement* At(int32_t index) const { return index < 0 ? nullptr : &elements[static_cast<size_t>(index)]; }
  std::forward_list<std::string> kept_;  // stable addresses, nothing allocated when empty
};

// The tree of a parsed document (its root element and everything below).
XmlElements ElementsOf(const tinyxml2::XMLDocument& doc);

// "annotation/object[3]/bndbox": an element's path for messages, built only when a
// message needs it (a chain of parts on the caller's stack, nothing allocated).
class XmlPath {
 public:
  // A first part, with "[index]" after it when index > 0.
  explicit XmlPath(std::string_view name, int index = 0) : name_(name), index_(index) {}
  XmlPath(const XmlPath& parent, std::string_view name) : parent_(&parent), name_(name) {}
  std::string Text() const;

 private:
  const XmlPath* parent_ = nullptr;
  std::string_view name_;
  int index_ = 0;
};

// "annotation/object[2]/bndbox (line 25)" for messages.
std::string Place(const XmlPath& path, const XmlElement& element);

// The finite number in <name> under `parent`; fails "missing <name>" at the parent, or
// naming the bad text at the child.
Result<double> ChildNumber(const XmlElements& xml, const XmlElement& parent, std::string_view name,
                           const std::string& path, const XmlPath& parent_path);

// Element -> JSON: an element with only text becomes its text (a string); an element with
// children or XML attributes becomes an object whose keys are the child names (repeated
// children become an array), "@name" for XML attributes and "#text" for text beside
// children. formats/xml_tree.h's AppendJson is the inverse.
nlohmann::json ElementToJson(const XmlElements& xml, const XmlElement& element);

}  // namespace graspkit::formats
