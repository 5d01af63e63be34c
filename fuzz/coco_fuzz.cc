// SPDX-License-Identifier: MIT
// COCO instances (formats/coco.h): images, categories, annotations with polygons and RLE
// (compressed and uncompressed), and the results read against them. Choice bit 0:
// lenient; bit 1: the bytes are results for a fixed three-image ground truth instead.
#include <optional>

#include "core/report.h"
#include "formats/coco.h"
#include "fuzz/fuzz_input.h"

namespace {

const graspkit::Dataset& Truth() {
  static const graspkit::Dataset truth = [] {
    graspkit::Report report;
    constexpr const char* kTruth = R"({"images": [
        {"id": 1, "file_name": "a.jpg", "width": 64, "height": 48},
        {"id": 2, "file_name": "b.jpg", "width": 32, "height": 32},
        {"id": 7, "file_name": "c.jpg", "width": 100, "height": 20}],
      "categories": [{"id": 1, "name": "cup"}, {"id": 3, "name": "box", "keypoints": ["a", "b"]}],
      "annotations": [
        {"id": 1, "image_id": 1, "category_id": 1, "bbox": [1, 2, 10, 12], "area": 120, "iscrowd": 0,
         "segmentation": [[1, 2, 11, 2, 11, 14, 1, 14]]},
        {"id": 2, "image_id": 7, "category_id": 3, "bbox": [5, 5, 20, 10], "area": 200, "iscrowd": 1,
         "segmentation": {"size": [20, 100], "counts": [505, 10, 90, 10, 1385]}},
        {"id": 3, "image_id": 2, "category_id": 3, "bbox": [0, 0, 4, 4], "area": 16, "iscrowd": 0,
         "keypoints": [1, 1, 2, 3, 3, 2], "num_keypoints": 2}]})";
    auto parsed = graspkit::formats::ParseCoco(kTruth, "truth.json", {}, report);
    if (!parsed) __builtin_trap();  // the fixed truth must parse
    return *std::move(parsed);
  }();
  return truth;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit::formats;
  const auto in = graspkit::fuzz::Split(data, size);
  ReadOptions options;
  options.lenient = in.choice & 1;
  graspkit::Report report;
  if (in.choice & 2) {
    (void)ParseCocoResults(in.bytes, "results.json", Truth(), options, report);
    (void)ParseCocoDetections(in.bytes, "results.json", Truth(), options, report);
  } else {
    (void)ParseCoco(in.bytes, "instances.json", options, report);
  }
  return 0;
}
