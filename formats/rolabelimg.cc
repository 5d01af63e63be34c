// SPDX-License-Identifier: MIT
#include "formats/rolabelimg.h"

#include <cmath>

#include <fmt/format.h>

#include "core/angle_conventions.h"
#include "formats/text_numbers.h"
#include "formats/voc.h"
#include "formats/voc_layout.h"
#include "formats/xml_elements.h"
#include "formats/xml_tree.h"

namespace graspkit::formats {

Result<RotatedBox> ParseRoBndBox(const XmlElements& xml, const XmlElement& e, const std::string& path,
                                 const XmlPath& element_path) {
  GRASPKIT_TRY(const double cx, ChildNumber(xml, e, "cx", path, element_path));
  GRASPKIT_TRY(const double cy, ChildNumber(xml, e, "cy", path, element_path));
  GRASPKIT_TRY(const double w, ChildNumber(xml, e, "w", path, element_path));
  GRASPKIT_TRY(const double h, ChildNumber(xml, e, "h", path, element_path));
  GRASPKIT_TRY(const double angle, ChildNumber(xml, e, "angle", path, element_path));
  if (!(w > 0) || !(h > 0))
    return Fail(fmt::format("rotated box has no area (w {}, h {})", FormatNumber(w), FormatNumber(h)), path,
                Place(element_path, e));
  return FromRoLabelImg(cx, cy, w, h, angle);
}

tinyxml2::XMLElement* AppendRoBndBox(tinyxml2::XMLElement* object, const RotatedBox& box) {
  const RotatedBox r = ToRoLabelImg(box);
  tinyxml2::XMLElement* e = object->InsertNewChildElement("robndbox");
  AppendText(e, "cx", FormatNumber(r.cx));
  AppendText(e, "cy", FormatNumber(r.cy));
  AppendText(e, "w", FormatNumber(r.w));
  AppendText(e, "h", FormatNumber(r.h));
  AppendText(e, "angle", FormatNumber(r.angle_rad));
  return e;
}

int DetectRoLabelImg(const fs::path& path) { return DetectXmlDataset(path, XmlDialect::kRoLabelImg); }

Result<Dataset> ReadRoLabelImg(const fs::path& path, const ReadOptions& options, Report& report) {
  return ReadXmlDataset(path, options, report);
}

Result<std::unique_ptr<SampleSource>> OpenRoLabelImgSource(const fs::path& path, const ReadOptions& options, Report& report) {
  return OpenXmlSource(path, Format::kRoLabelImg, options, report);
}

Result<std::unique_ptr<SampleSink>> OpenRoLabelImgSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                       const WriteOptions& options) {
  return OpenXmlSink(header, count, target, options, XmlDialect::kRoLabelImg);
}

Result<std::vector<ImagePlacement>> WriteRoLabelImg(const Dataset& dataset, const WriteTarget& target,
                                                    const WriteOptions& options, Report& report) {
  return WriteThroughSink(OpenRoLabelImgSink, dataset, target, options, report);
}

Capabilities RoLabelImgCapabilities() {
  Capabilities caps = VocCapabilities();
  caps.geometry = {GeometryKind::kBox, GeometryKind::kRotatedBox};
  // No segmentation images: VOC's masks beside boxes stay VOC's.
  caps.bbox = caps.mask_keeps_box = caps.masks_exclusive = false;
  caps.mask_sources.clear();
  return caps;
}

}  // namespace graspkit::formats
