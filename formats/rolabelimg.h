// SPDX-License-Identifier: MIT
// roLabelImg XML (cgvict/roLabelImg): VOC files whose objects carry <type>bndbox</type> or
// <type>robndbox</type>; files without <type> are plain VOC and read as such.
//
// <robndbox>: cx, cy, w, h in pixels (continuous frame) and angle in radians in [0, pi),
// clockwise on screen, w = the edge drawn horizontally (not necessarily the longer one).
// Read into the canonical RotatedBox (w >= h, angle in [-pi/2, pi/2)); written back with
// w >= h and angle in [0, pi), so a box with w < h comes back with w and h swapped and
// the angle turned by pi/2 (the same rectangle). <bndbox> follows VocOffset as in VOC.
// The root's verified="yes|no" is kept as the sample attribute "verified".
//
// Layout: read like VOC (a flat folder of XML beside the images, as roLabelImg saves by
// default, or Annotations/ + JPEGImages/); written in the VOC layout with ImageSets.
#pragma once

#include <filesystem>
#include <string>

#include <tinyxml2.h>

#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"

namespace graspkit::formats {

class XmlElements;
struct XmlElement;
class XmlPath;

// Reads <robndbox> of `xml` (formats/xml_elements.h; `element_path` names it in messages).
Result<RotatedBox> ParseRoBndBox(const XmlElements& xml, const XmlElement& robndbox, const std::string& path,
                                 const XmlPath& element_path);
// Appends <robndbox> for `box` to `object`.
tinyxml2::XMLElement* AppendRoBndBox(tinyxml2::XMLElement* object, const RotatedBox& box);

// Registry entry (formats/registry.h).
int DetectRoLabelImg(const std::filesystem::path& path);
Result<Dataset> ReadRoLabelImg(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::unique_ptr<SampleSource>> OpenRoLabelImgSource(const std::filesystem::path& path, const ReadOptions& options,
                                                           Report& report);
Result<std::unique_ptr<SampleSink>> OpenRoLabelImgSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                       const WriteOptions& options);
Result<std::vector<ImagePlacement>> WriteRoLabelImg(const Dataset& dataset, const WriteTarget& target,
                                                    const WriteOptions& options, Report& report);
Capabilities RoLabelImgCapabilities();

}  // namespace graspkit::formats
