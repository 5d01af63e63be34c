// SPDX-License-Identifier: MIT
#include "formats/voc.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/rle.h"
#include "formats/rolabelimg.h"
#include "formats/text_numbers.h"
#include "formats/voc_layout.h"
#include "formats/voc_segmentation.h"
#include "formats/xml_tree.h"

namespace graspkit::formats {
namespace {

using tinyxml2::XMLElement;

// Adds `value` under `key`, turning a repeated key into an array (repeated <part>).
void AddAttribute(Attributes& attributes, const std::string& key, nlohmann::json value) {
  auto it = attributes.find(key);
  if (it == attributes.end()) {
    attributes.emplace(key, std::move(value));
    return;
  }
  if (!it->second.is_array()) it->second = nlohmann::json::array({it->second});
  it->second.push_back(std::move(value));
}

// Children of `element` other than `known`, as one JSON object (null when none).
nlohmann::json ExtraChildren(const XMLElement* element, std::initializer_list<const char*> known) {
  Attributes extra;
  for (const XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
    bool is_known = false;
    for (const char* k : known) is_known = is_known || std::string(child->Name()) == k;
    if (!is_known) AddAttribute(extra, child->Name(), ElementToJson(child));
  }
  if (extra.empty()) return nullptr;
  return nlohmann::json(extra);
}

Result<bool> ParseFlag(const XMLElement* element, const std::string& path, const std::string& object_path) {
  const std::string_view text = TextOf(element);
  if (text.empty() || text == "0" || text == "false") return false;
  if (text == "1" || text == "true") return true;
  return Fail("expected 0 or 1, got '" + std::string(text) + "'", path,
              Place(object_path + "/" + element->Name(), element));
}

Result<double> ChildNumber(const XMLElement* parent, const char* name, const std::string& path,
                           const std::string& parent_path) {
  const XMLElement* child = parent->FirstChildElement(name);
  if (!child) return Fail(std::string("missing <") + name + ">", path, Place(parent_path, parent));
  const std::string_view text = TextOf(child);
  if (const std::optional<double> value = ParseDouble(text); value && std::isfinite(*value)) return *value;
  return ParseFinite(text, path, Place(parent_path + "/" + name, child));  // the error, with its place
}

Result<Box> ParseBndBox(const XMLElement* e, const std::string& path, const std::string& where, VocOffset offset) {
  GRASPKIT_TRY(const double xmin, ChildNumber(e, "xmin", path, where));
  GRASPKIT_TRY(const double ymin, ChildNumber(e, "ymin", path, where));
  GRASPKIT_TRY(const double xmax, ChildNumber(e, "xmax", path, where));
  GRASPKIT_TRY(const double ymax, ChildNumber(e, "ymax", path, where));
  const double shift = offset == VocOffset::kOneBased ? 1 : 0;
  const Box box{xmin - shift, ymin - shift, xmax, ymax};
  if (!(box.x1 > box.x0) || !(box.y1 > box.y0))
    return Fail(fmt::format("box has no area (xmin {}, ymin {}, xmax {}, ymax {}, {} VOC coordinates)",
                            FormatNumber(xmin), FormatNumber(ymin), FormatNumber(xmax), FormatNumber(ymax),
                            offset == VocOffset::kOneBased ? "1-based" : "0-based"),
                path, Place(where, e));
  return box;
}

Result<Object> ParseObject(const XMLElement* e, const std::string& path, const std::string& where, VocOffset offset,
                           std::string& class_name) {
  Object object;
  const XMLElement* name = e->FirstChildElement("name");
  if (!name) return Fail("object has no <name>", path, Place(where, e));
  class_name = std::string(TextOf(name));
  if (class_name.empty()) return Fail("empty <name>", path, Place(where + "/name", name));

  const XMLElement* type = e->FirstChildElement("type");
  const XMLElement* bndbox = e->FirstChildElement("bndbox");
  const XMLElement* robndbox = e->FirstChildElement("robndbox");
  const std::string type_text(TextOf(type));
  if (type && type_text != "bndbox" && type_text != "robndbox")
    return Fail("unknown <type> '" + type_text + "' (expected bndbox or robndbox)", path,
                Place(where + "/type", type));
  const bool rotated = type ? type_text == "robndbox" : (robndbox && !bndbox);
  if (rotated) {
    if (!robndbox) return Fail("object has no <robndbox>", path, Place(where, e));
    GRASPKIT_TRY(object.geometry, ParseRoBndBox(robndbox, path, where + "/robndbox"));
    if (nlohmann::json extra = ExtraChildren(robndbox, {"cx", "cy", "w", "h", "angle"}); !extra.is_null())
      object.attributes["robndbox"] = std::move(extra);
  } else {
    if (!bndbox)
      return Fail(type ? "object has no <bndbox>" : "object has no <bndbox> or <robndbox>", path, Place(where, e));
    GRASPKIT_TRY(object.geometry, ParseBndBox(bndbox, path, where + "/bndbox", offset));
    if (nlohmann::json extra = ExtraChildren(bndbox, {"xmin", "ymin", "xmax", "ymax"}); !extra.is_null())
      object.attributes["bndbox"] = std::move(extra);
  }

  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
    object.attributes[std::string("@") + a->Name()] = a->Value();
  for (const XMLElement* child = e->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string_view tag = child->Name();
    if (tag == "name" || tag == "type" || tag == "bndbox" || tag == "robndbox") continue;
    if (tag == "truncated") {
      GRASPKIT_TRY(object.truncated, ParseFlag(child, path, where));
    } else if (tag == "difficult") {
      GRASPKIT_TRY(object.difficult, ParseFlag(child, path, where));
    } else if (tag == "occluded") {
      GRASPKIT_TRY(object.occluded, ParseFlag(child, path, where));
    } else if (tag == "iscrowd") {
      GRASPKIT_TRY(object.iscrowd, ParseFlag(child, path, where));
    } else if (tag == "group_id" || tag == "track_id") {
      const std::string child_path = where + "/" + child->Name();
      GRASPKIT_TRY(const int64_t id, ParseInteger(TextOf(child), path, Place(child_path, child)));
      (tag == "group_id" ? object.group_id : object.track_id) = static_cast<int>(id);
    } else if (tag == "score") {
      const std::string child_path = where + "/" + child->Name();
      GRASPKIT_TRY(object.score, ParseFinite(TextOf(child), path, Place(child_path, child)));
    } else {
      AddAttribute(object.attributes, child->Name(), ElementToJson(child));
    }
  }
  return object;
}

Result<int> SizeField(const XMLElement* size, const char* name, const std::string& path) {
  const XMLElement* child = size->FirstChildElement(name);
  if (!child || TextOf(child).empty()) return 0;
  const std::string where = Place(std::string("annotation/size/") + name, child);
  GRASPKIT_TRY(const int64_t value, ParseInteger(TextOf(child), path, where));
  if (value < 0 || value > 1000000)
    return Fail("expected a size between 0 and 1000000, got " + std::to_string(value), path, where);
  return static_cast<int>(value);
}

void AppendAttributes(XMLElement* parent, const Attributes& attributes, std::initializer_list<const char*> skip,
                      Report& report) {
  for (const auto& [key, value] : attributes) {
    bool skipped = IsPrivateHintKey(key) || key.rfind('@', 0) == 0;
    for (const char* s : skip) skipped = skipped || key == s;
    if (skipped) continue;
    if (!AppendJson(parent, key, value)) report.Count("attributes not representable in XML: dropped");
  }
}

// XML attributes ("@name" keys, and roLabelImg's "verified") on `element`.
void SetXmlAttributes(XMLElement* element, const Attributes& attributes) {
  for (const auto& [key, value] : attributes) {
    std::string name;
    if (key == "verified") name = key;
    if (key.size() > 1 && key[0] == '@') name = key.substr(1);
    if (name.empty() || !IsXmlName(name) || value.is_structured()) continue;
    element->SetAttribute(name.c_str(), value.is_string() ? value.get<std::string>().c_str() : value.dump().c_str());
  }
}

void AppendCoordinate(XMLElement* parent, const char* name, double value, bool& fractional) {
  fractional = fractional || value != std::floor(value);
  AppendText(parent, name, FormatNumber(value));
}

void AppendExtraChildren(XMLElement* element, const Attributes& attributes, const char* key) {
  auto it = attributes.find(key);
  if (it == attributes.end() || !it->second.is_object()) return;
  for (const auto& [name, value] : it->second.items()) AppendJson(element, name, value);
}

}  // namespace

std::string ParsedXml::ObjectWhere(size_t k) const {
  return "annotation/object[" + std::to_string(object_numbers[k]) + "] (line " + std::to_string(object_lines[k]) + ")";
}

Result<ParsedXml> ParseVocXml(const std::string& bytes, const std::string& path, VocOffset offset, bool lenient) {
  tinyxml2::XMLDocument doc;
  GRASPKIT_RETURN_IF_ERROR(ParseXml(doc, bytes, path));
  const XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "annotation")
    return Fail(std::string("expected the root element <annotation>, found <") + root->Name() + ">", path,
                Place(root->Name(), root));
  ParsedXml parsed;
  Sample& sample = parsed.sample;
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    sample.attributes[name == "verified" ? name : "@" + name] = a->Value();
  }
  int object_index = 0;
  for (const XMLElement* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    if (tag == "filename") {
      parsed.filename = std::string(TextOf(child));
    } else if (tag == "size") {
      parsed.size_line = child->GetLineNum();
      GRASPKIT_TRY(sample.width, SizeField(child, "width", path));
      GRASPKIT_TRY(sample.height, SizeField(child, "height", path));
      GRASPKIT_TRY(sample.channels, SizeField(child, "depth", path));
      if (nlohmann::json extra = ExtraChildren(child, {"width", "height", "depth"}); !extra.is_null())
        sample.attributes["size"] = std::move(extra);
    } else if (tag == "object") {
      const std::string where = "annotation/object[" + std::to_string(++object_index) + "]";
      std::string class_name;
      Result<Object> object = ParseObject(child, path, where, offset, class_name);
      if (object) {
        sample.objects.push_back(std::move(*object));
        parsed.class_names.push_back(std::move(class_name));
        parsed.object_numbers.push_back(object_index);
        parsed.object_lines.push_back(child->GetLineNum());
      } else if (lenient) {
        parsed.skipped.push_back(object.error());
      } else {
        return tl::unexpected(object.error());
      }
    } else {
      AddAttribute(sample.attributes, tag, ElementToJson(child));
    }
  }
  return parsed;
}

std::string FormatVocXml(const Sample& sample, const Dataset& dataset, const std::string& filename,
                         XmlDialect dialect, VocOffset offset, Report& report) {
  tinyxml2::XMLDocument doc;
  XMLElement* root = doc.NewElement("annotation");
  doc.InsertFirstChild(root);
  SetXmlAttributes(root, sample.attributes);
  for (const char* key : {"folder"})
    if (auto it = sample.attributes.find(key); it != sample.attributes.end()) AppendJson(root, key, it->second);
  AppendText(root, "filename", filename);
  for (const char* key : {"path", "source", "owner"})
    if (auto it = sample.attributes.find(key); it != sample.attributes.end()) AppendJson(root, key, it->second);
  if (sample.width > 0 || sample.height > 0 || sample.channels > 0 || sample.attributes.count("size")) {
    XMLElement* size = root->InsertNewChildElement("size");
    if (sample.width > 0) AppendText(size, "width", std::to_string(sample.width));
    if (sample.height > 0) AppendText(size, "height", std::to_string(sample.height));
    if (sample.channels > 0) AppendText(size, "depth", std::to_string(sample.channels));
    AppendExtraChildren(size, sample.attributes, "size");
  }
  if (HasMask(sample)) AppendText(root, "segmented", "1");
  else if (auto it = sample.attributes.find("segmented"); it != sample.attributes.end())
    AppendJson(root, "segmented", it->second);
  AppendAttributes(root, sample.attributes, {"folder", "path", "source", "owner", "size", "segmented", "verified"},
                   report);

  const double shift = offset == VocOffset::kOneBased ? 1 : 0;
  int64_t fractional_boxes = 0;
  for (const Object& object : sample.objects) {
    XMLElement* e = root->InsertNewChildElement("object");
    SetXmlAttributes(e, object.attributes);
    const RotatedBox* rotated = std::get_if<RotatedBox>(&object.geometry);
    if (dialect == XmlDialect::kRoLabelImg) AppendText(e, "type", rotated ? "robndbox" : "bndbox");
    AppendText(e, "name", dataset.CategoryName(object.category_id));
    if (auto it = object.attributes.find("pose"); it != object.attributes.end()) AppendJson(e, "pose", it->second);
    AppendText(e, "truncated", object.truncated ? "1" : "0");
    AppendText(e, "difficult", object.difficult ? "1" : "0");
    if (object.occluded) AppendText(e, "occluded", "1");
    if (object.iscrowd) AppendText(e, "iscrowd", "1");
    if (object.group_id) AppendText(e, "group_id", std::to_string(*object.group_id));
    if (object.track_id) AppendText(e, "track_id", std::to_string(*object.track_id));
    if (object.score) AppendText(e, "score", FormatNumber(*object.score));
    if (rotated) {
      XMLElement* r = AppendRoBndBox(e, *rotated);
      AppendExtraChildren(r, object.attributes, "robndbox");
    } else {
      // A mask's box is its stored bbox (the outline's exact extent), else its pixels' extent.
      const Mask* mask = std::get_if<Mask>(&object.geometry);
      const Box box = !mask ? std::get<Box>(object.geometry) : object.bbox ? *object.bbox : rle::BoundingBox(*mask);
      XMLElement* b = e->InsertNewChildElement("bndbox");
      bool fractional = false;
      AppendCoordinate(b, "xmin", box.x0 + shift, fractional);
      AppendCoordinate(b, "ymin", box.y0 + shift, fractional);
      AppendCoordinate(b, "xmax", box.x1, fractional);
      AppendCoordinate(b, "ymax", box.y1, fractional);
      AppendExtraChildren(b, object.attributes, "bndbox");
      fractional_boxes += fractional ? 1 : 0;
    }
    AppendAttributes(e, object.attributes, {"pose", "bndbox", "robndbox"}, report);
  }
  report.Count("boxes written with fractional VOC coordinates (some VOC loaders expect integers)",
               fractional_boxes);
  return PrintXml(doc);
}

int DetectVoc(const fs::path& path) { return DetectXmlDataset(path, XmlDialect::kVoc); }

Result<Dataset> ReadVoc(const fs::path& path, const ReadOptions& options, Report& report) {
  if (IsSegmentationOnlyFolder(path)) return ReadSegmentationFolder(path, options, report);
  return ReadXmlDataset(path, options, report);
}

Result<std::unique_ptr<SampleSink>> OpenVocSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                const WriteOptions& options) {
  return OpenXmlSink(header, count, target, options, XmlDialect::kVoc);
}

Result<std::vector<ImagePlacement>> WriteVoc(const Dataset& dataset, const WriteTarget& target,
                                             const WriteOptions& options, Report& report) {
  return WriteThroughSink(OpenVocSink, dataset, target, options, report);
}

Capabilities VocCapabilities() {
  Capabilities caps;
  // Boxes in the XML; outlines also as masks in SegmentationObject (formats/voc_segmentation.h).
  caps.geometry = {GeometryKind::kBox, GeometryKind::kMask};
  caps.mask_sources = {GeometryKind::kPolygon, GeometryKind::kCircle, GeometryKind::kMask};
  caps.mask_keeps_box = true;
  caps.bbox = true;
  caps.masks_exclusive = true;
  caps.difficult = caps.truncated = caps.occluded = caps.iscrowd = true;
  caps.group_id = caps.track_id = caps.score = true;
  caps.object_attributes = caps.sample_attributes = true;
  caps.splits = true;
  return caps;
}

}  // namespace graspkit::formats
