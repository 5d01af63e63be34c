// SPDX-License-Identifier: MIT
// ParseVocXml (formats/voc.h): the element tree of the file (the fast scanner's, else
// tinyxml2's), then the sample. Places in messages are built only for messages.
#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "formats/rolabelimg.h"
#include "formats/text_numbers.h"
#include "formats/voc.h"
#include "formats/xml_elements.h"
#include "formats/xml_scan.h"
#include "formats/xml_tree.h"

namespace graspkit::formats {
namespace {

// Adds `value` under `key`, turning a repeated key into an array (repeated <part>).
void AddAttribute(Attributes& attributes, std::string key, nlohmann::json value) {
  auto it = attributes.find(key);
  if (it == attributes.end()) {
    attributes.emplace(std::move(key), std::move(value));
    return;
  }
  if (!it->second.is_array()) it->second = nlohmann::json::array({it->second});
  it->second.push_back(std::move(value));
}

// Children of `element` other than `known`, as one JSON object (null when none).
nlohmann::json ExtraChildren(const XmlElements& xml, const XmlElement& element,
                             std::initializer_list<std::string_view> known) {
  Attributes extra;
  for (const XmlElement* child = xml.FirstChild(element); child; child = xml.Next(*child))
    if (std::find(known.begin(), known.end(), child->name) == known.end())
      AddAttribute(extra, std::string(child->name), ElementToJson(xml, *child));
  if (extra.empty()) return nullptr;
  return nlohmann::json(extra);
}

Result<bool> ParseFlag(const XmlElement& element, const std::string& path, const XmlPath& object_path) {
  const std::string_view text = element.text;
  if (text.empty() || text == "0" || text == "false") return false;
  if (text == "1" || text == "true") return true;
  return Fail("expected 0 or 1, got '" + std::string(text) + "'", path, Place(XmlPath(object_path, element.name), element));
}

Result<Box> ParseBndBox(const XmlElements& xml, const XmlElement& e, const std::string& path, const XmlPath& where,
                        VocOffset offset) {
  GRASPKIT_TRY(const double xmin, ChildNumber(xml, e, "xmin", path, where));
  GRASPKIT_TRY(const double ymin, ChildNumber(xml, e, "ymin", path, where));
  GRASPKIT_TRY(const double xmax, ChildNumber(xml, e, "xmax", path, where));
  GRASPKIT_TRY(const double ymax, ChildNumber(xml, e, "ymax", path, where));
  const double shift = offset == VocOffset::kOneBased ? 1 : 0;
  const Box box{xmin - shift, ymin - shift, xmax, ymax};
  if (!(box.x1 > box.x0) || !(box.y1 > box.y0))
    return Fail(fmt::format("box has no area (xmin {}, ymin {}, xmax {}, ymax {}, {} VOC coordinates)",
                            FormatNumber(xmin), FormatNumber(ymin), FormatNumber(xmax), FormatNumber(ymax),
                            offset == VocOffset::kOneBased ? "1-based" : "0-based"),
                path, Place(where, e));
  return box;
}

Result<Object> ParseObject(const XmlElements& xml, const XmlElement& e, const std::string& path, const XmlPath& where,
                           VocOffset offset, VocExtras extras, std::string& class_name) {
  const bool keep = extras == VocExtras::kKeep;
  Object object;
  const XmlElement* name = xml.Child(e, "name");
  if (!name) return Fail("object has no <name>", path, Place(where, e));
  class_name = std::string(name->text);
  if (class_name.empty()) return Fail("empty <name>", path, Place(XmlPath(where, "name"), *name));

  const XmlElement* type = xml.Child(e, "type");
  const XmlElement* bndbox = xml.Child(e, "bndbox");
  const XmlElement* robndbox = xml.Child(e, "robndbox");
  const std::string_view type_text = type ? type->text : std::string_view();
  if (type && type_text != "bndbox" && type_text != "robndbox")
    return Fail("unknown <type> '" + std::string(type_text) + "' (expected bndbox or robndbox)", path,
                Place(XmlPath(where, "type"), *type));
  const bool rotated = type ? type_text == "robndbox" : (robndbox && !bndbox);
  if (rotated) {
    if (!robndbox) return Fail("object has no <robndbox>", path, Place(where, e));
    GRASPKIT_TRY(object.geometry, ParseRoBndBox(xml, *robndbox, path, XmlPath(where, "robndbox")));
    if (nlohmann::json extra = keep ? ExtraChildren(xml, *robndbox, {"cx", "cy", "w", "h", "angle"}) : nullptr;
        !extra.is_null())
      object.attributes["robndbox"] = std::move(extra);
  } else {
    if (!bndbox)
      return Fail(type ? "object has no <bndbox>" : "object has no <bndbox> or <robndbox>", path, Place(where, e));
    GRASPKIT_TRY(object.geometry, ParseBndBox(xml, *bndbox, path, XmlPath(where, "bndbox"), offset));
    if (nlohmann::json extra = keep ? ExtraChildren(xml, *bndbox, {"xmin", "ymin", "xmax", "ymax"}) : nullptr;
        !extra.is_null())
      object.attributes["bndbox"] = std::move(extra);
  }

  if (keep)
    for (const XmlAttribute& a : xml.Attributes(e)) object.attributes[std::string("@").append(a.name)] = std::string(a.value);
  for (const XmlElement* child = xml.FirstChild(e); child; child = xml.Next(*child)) {
    const std::string_view tag = child->name;
    if (tag == "name" || tag == "type" || tag == "bndbox" || tag == "robndbox") continue;
    if (tag == "truncated") {
      GRASPKIT_TRY(object.truncated, ParseFlag(*child, path, where));
    } else if (tag == "difficult") {
      GRASPKIT_TRY(object.difficult, ParseFlag(*child, path, where));
    } else if (tag == "occluded") {
      GRASPKIT_TRY(object.occluded, ParseFlag(*child, path, where));
    } else if (tag == "iscrowd") {
      GRASPKIT_TRY(object.iscrowd, ParseFlag(*child, path, where));
    } else if (tag == "group_id" || tag == "track_id") {
      GRASPKIT_TRY(const int64_t id, ParseInteger(child->text, path, Place(XmlPath(where, tag), *child)));
      (tag == "group_id" ? object.group_id : object.track_id) = static_cast<int>(id);
    } else if (tag == "score") {
      // The place is built only for a bad number.
      if (const std::optional<double> score = ParseDouble(child->text); score && std::isfinite(*score)) {
        object.score = *score;
      } else {
        GRASPKIT_TRY(object.score, ParseFinite(child->text, path, Place(XmlPath(where, tag), *child)));
      }
    } else if (keep) {
      AddAttribute(object.attributes, std::string(tag), ElementToJson(xml, *child));
    }
  }
  return object;
}

Result<int> SizeField(const XmlElements& xml, const XmlElement& size, std::string_view name, const std::string& path) {
  const XmlElement* child = xml.Child(size, name);
  if (!child || child->text.empty()) return 0;
  const std::optional<int64_t> quick = ParseInt(child->text);
  if (quick && *quick >= 0 && *quick <= 1000000) return static_cast<int>(*quick);  // no place needed
  const std::string where = Place(XmlPath(XmlPath("annotation/size"), name), *child);
  GRASPKIT_TRY(const int64_t value, ParseInteger(child->text, path, where));
  if (value < 0 || value > 1000000)
    return Fail("expected a size between 0 and 1000000, got " + std::to_string(value), path, where);
  return static_cast<int>(value);
}

Result<ParsedXml> ParseVocElements(const XmlElements& xml, const std::string& path, VocOffset offset, bool lenient,
                                   VocExtras extras) {
  const bool keep = extras == VocExtras::kKeep;
  const XmlElement& root = xml.Root();
  if (root.name != "annotation")
    return Fail("expected the root element <annotation>, found <" + std::string(root.name) + ">", path,
                Place(XmlPath(root.name), root));
  ParsedXml parsed;
  Sample& sample = parsed.sample;
  for (const XmlAttribute& a : keep ? xml.Attributes(root) : std::span<const XmlAttribute>())
    sample.attributes[a.name == "verified" ? std::string(a.name) : std::string("@").append(a.name)] = std::string(a.value);
  size_t objects = 0;  // to size the per-object lists once
  for (const XmlElement* child = xml.FirstChild(root); child; child = xml.Next(*child)) objects += child->name == "object";
  sample.objects.reserve(objects);
  parsed.class_names.reserve(objects);
  parsed.object_numbers.reserve(objects);
  parsed.object_lines.reserve(objects);
  int object_index = 0;
  for (const XmlElement* child = xml.FirstChild(root); child; child = xml.Next(*child)) {
    const std::string_view tag = child->name;
    if (tag == "filename") {
      parsed.filename = std::string(child->text);
    } else if (tag == "size") {
      parsed.size_line = child->line;
      GRASPKIT_TRY(sample.width, SizeField(xml, *child, "width", path));
      GRASPKIT_TRY(sample.height, SizeField(xml, *child, "height", path));
      GRASPKIT_TRY(sample.channels, SizeField(xml, *child, "depth", path));
      if (nlohmann::json extra = keep ? ExtraChildren(xml, *child, {"width", "height", "depth"}) : nullptr;
          !extra.is_null())
        sample.attributes["size"] = std::move(extra);
    } else if (tag == "object") {
      const XmlPath where("annotation/object", ++object_index);
      std::string class_name;
      Result<Object> object = ParseObject(xml, *child, path, where, offset, extras, class_name);
      if (object) {
        sample.objects.push_back(std::move(*object));
        parsed.class_names.push_back(std::move(class_name));
        parsed.object_numbers.push_back(object_index);
        parsed.object_lines.push_back(child->line);
      } else if (lenient) {
        parsed.skipped.push_back(object.error());
      } else {
        return tl::unexpected(object.error());
      }
    } else if (keep) {
      AddAttribute(sample.attributes, std::string(tag), ElementToJson(xml, *child));
    }
  }
  return parsed;
}

}  // namespace

std::string ParsedXml::ObjectWhere(size_t k) const {
  return fmt::format("annotation/object[{}] (line {})", object_numbers[k], object_lines[k]);  // one allocation
}

Result<ParsedXml> ParseVocXml(const std::string& bytes, const std::string& path, VocOffset offset, bool lenient,
                              VocExtras extras) {
  if (const std::optional<XmlElements> scanned = ScanXml(bytes))
    return ParseVocElements(*scanned, path, offset, lenient, extras);
  tinyxml2::XMLDocument doc;  // unusual or malformed: tinyxml2 reads it, or names the error
  GRASPKIT_RETURN_IF_ERROR(ParseXml(doc, bytes, path));
  return ParseVocElements(ElementsOf(doc), path, offset, lenient, extras);
}

}  // namespace graspkit::formats
