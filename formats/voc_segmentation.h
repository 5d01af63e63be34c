// SPDX-License-Identifier: MIT
// Pascal VOC segmentation images (formats/voc.h), private to formats/:
//
//   SegmentationObject/<id>.png  palette PNG, pixel = the number of the <object> of
//                                Annotations/<id>.xml it belongs to (1, 2, ...); 0
//                                background, 255 void (VOC's border band, labelme's
//                                __ignore__ regions)
//   SegmentationClass/<id>.png   palette PNG, pixel = class index; 0 background, 255 void
//   ImageSets/Segmentation/<split>.txt   the segmented images of each split
//   class_names.txt              class index -> name, one per line from index 0 (labelme's
//                                labelme2voc writes it); without it, VOC's 20 classes
//
// Reading a VOC tree, object k of an annotation becomes a Mask (its pixels equal to k in
// SegmentationObject) keeping its <bndbox> as Object::bbox. A folder of segmentation
// images without Annotations (labelme2voc's instance and semantic output) is read on its
// own: one object per instance value, classed by the majority of its SegmentationClass
// pixels; with only SegmentationClass, one object per class present.
//
// Writing, masks (VOC holds polygons, circles and masks as masks beside their boxes) are
// painted in object order into one label image (derive makes them exclusive: a later
// object covers an earlier one, counted); class indices are VOC's own when every class
// is one of its 20, else the dataset's category order (a category named _background_ is
// index 0); class_names.txt says which.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "formats/registry.h"
#include "formats/voc.h"

namespace graspkit::formats {

// VOC's 20 classes, in index order from 1.
const std::vector<std::string>& VocClassNames();

// Whether some object of `sample` is a Mask (what SegmentationObject holds).
bool HasMask(const Sample& sample);

// Whether `root` holds segmentation images but no Annotations folder.
bool IsSegmentationOnlyFolder(const std::filesystem::path& root);

// Whether `root` has a SegmentationObject folder (without one, AttachSegmentationMasks
// has nothing to attach: callers skip it and its file look-up per annotation).
bool HasSegmentationObjects(const std::filesystem::path& root);

// Gives the objects of `parsed` (a file of a VOC tree at `root` whose annotation stem is
// `id`) their masks from SegmentationObject/<id>.png when it exists. Fails on an
// unreadable PNG or one whose size differs from <size>.
Status AttachSegmentationMasks(const std::filesystem::path& root, const std::string& id, ParsedXml& parsed,
                               Report& report);

// Reads a segmentation-only folder (IsSegmentationOnlyFolder).
Result<Dataset> ReadSegmentationFolder(const std::filesystem::path& root, const ReadOptions& options, Report& report);

// Class index (the pixel value in SegmentationClass) of each category id of `dataset`,
// and the names of the indices from 0 (class_names.txt).
std::map<int, int> SegmentationClassIndices(const Dataset& dataset, std::vector<std::string>& names);

// Paints the masks of `sample` into SegmentationObject/<name>.png and
// SegmentationClass/<name>.png under `staging`. Returns whether it had masks (and so
// images); a sample without is not written.
Result<bool> WriteSegmentationImagesOf(const Sample& sample, const std::map<int, int>& class_index,
                                       const std::string& name, const std::filesystem::path& staging,
                                       Report& report);

// A sample with segmentation images: its output name and split.
struct SegmentedSample {
  std::string name;
  std::string split;
};

// class_names.txt and ImageSets/Segmentation/<split>.txt (with trainval) for the
// segmented samples, in order; nothing when there are none.
Status WriteSegmentationLists(const std::vector<SegmentedSample>& segmented, const std::vector<std::string>& class_names,
                              const std::filesystem::path& staging);

}  // namespace graspkit::formats
