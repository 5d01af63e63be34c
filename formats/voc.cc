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

Result<std::unique_ptr<SampleSource>> OpenVocSource(const fs::path& path, const ReadOptions& options, Report& report) {
  if (IsSegmentationOnlyFolder(path)) {
    GRASPKIT_TRY(Dataset dataset, ReadSegmentationFolder(path, options, report));
    return MakeWholeSource(Format::kVoc, std::move(dataset));
  }
  return OpenXmlSource(path, Format::kVoc, options, report);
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
