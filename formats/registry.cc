// SPDX-License-Identifier: MIT
#include "formats/registry.h"

#include "formats/coco.h"
#include "formats/dota.h"
#include "formats/grasp_lists.h"
#include "formats/labelme.h"
#include "formats/rolabelimg.h"
#include "formats/voc.h"
#include "formats/webdataset.h"
#include "formats/yolo.h"

namespace graspkit::formats {

const std::vector<FormatEntry>& RegisteredFormats() {
  static const std::vector<FormatEntry> kFormats = {
      {Format::kVoc, DetectVoc, ReadVoc, WriteVoc, VocCapabilities, OpenVocSink, OpenVocSource},
      {Format::kRoLabelImg, DetectRoLabelImg, ReadRoLabelImg, WriteRoLabelImg, RoLabelImgCapabilities, OpenRoLabelImgSink, OpenRoLabelImgSource},
      {Format::kLabelMe, DetectLabelMe, ReadLabelMe, WriteLabelMe, LabelMeCapabilities, OpenLabelMeSink, OpenLabelMeSource},
      {Format::kDota, DetectDota, ReadDota, WriteDota, DotaCapabilities, OpenDotaSink, OpenDotaSource},
      {Format::kCoco, DetectCoco, ReadCocoLayout, WriteCocoLayout, CocoCapabilities},
      {Format::kYolo, DetectYolo, ReadYolo, WriteYolo, YoloCapabilities, OpenYoloSink, OpenYoloSource},
      {Format::kYoloSeg, DetectYoloSeg, ReadYoloSeg, WriteYolo, YoloSegCapabilities, OpenYoloSink, OpenYoloSegSource},
      {Format::kYoloObb, DetectYoloObb, ReadYoloObb, WriteYolo, YoloObbCapabilities, OpenYoloSink, OpenYoloObbSource},
      {Format::kCornell, DetectCornell, ReadCornell, WriteCornell, CornellCapabilities},
      {Format::kJacquard, DetectJacquard, ReadJacquard, WriteJacquard, JacquardCapabilities},
      {Format::kBoxList, DetectBoxList, ReadBoxList, WriteBoxList, BoxListCapabilities},
      {Format::kWebDataset, DetectWebDataset, ReadWebDataset, WriteWebDataset, WebDatasetCapabilities,
       OpenWebDatasetSink, OpenWebDatasetSource, WebDatasetKeys},
  };
  return kFormats;
}

const FormatEntry* FindFormat(Format format) {
  for (const FormatEntry& entry : RegisteredFormats())
    if (entry.format == format) return &entry;
  return nullptr;
}

Result<const FormatEntry*> EntryFor(Format format, const char* action) {
  if (const FormatEntry* entry = FindFormat(format)) return entry;
  return Fail(std::string("this build cannot ") + action + " format '" + FormatName(format) + "'");
}

}  // namespace graspkit::formats
