// SPDX-License-Identifier: MIT
// YOLO label files as Ultralytics (and Darknet) read them: one .txt per image, one object
// per line, a 0-based class index then coordinates normalised by the image's width (x)
// and height (y) to [0, 1]:
//   yolo      class cx cy w h            -> Box
//   yolo-seg  class x1 y1 ... xn yn      -> Polygon (one ring, n >= 3)
//   yolo-obb  class x1 y1 x2 y2 x3 y3 x4 y4  -> Polygon (4 corners, order kept)
// An extra last value is a detection confidence (Ultralytics' save_conf) -> Object::score.
// Reading undoes the normalisation with the image's own size, so every label needs its
// image. Values are written in their shortest exact form (not Ultralytics' 6 decimals).
//
// Classes: index k is category id k + 1, named by data.yaml `names` (a list or a
// {index: name} map), or by ReadOptions::class_names, or "k" when neither names it. The
// writer numbers the categories 0.. in id order and writes `names` as a map.
//
// Layout (Ultralytics):
//   <root>/data.yaml                 train/val/test: image folders (or lists, or .txt
//                                     files of image paths) relative to `path`, which is
//                                     data.yaml's folder when absent
//   <root>/images/<split>/<image>    each image's labels at the same place below labels/
//   <root>/labels/<split>/<stem>.txt (the last "images" folder of the path -> "labels")
// A folder with images/ and labels/ but no data.yaml, and one data.yaml file, are read too.
// An image without a label file is a sample without objects (a background image). Samples
// without a split are written to the train split. Other data.yaml keys are kept as
// dataset attributes and written back.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"

namespace graspkit::formats {

struct ParsedYoloObject {
  Object object;  // category_id = class index + 1
  int line = 0;
};

// Parses one label file for an image of `width` x `height` pixels. `format` is kYolo,
// kYoloSeg or kYoloObb: kYolo and kYoloSeg read box lines (5 values, 6 with a
// confidence) and polygon lines (an odd count >= 7, even with a confidence), as
// Ultralytics' loader does; kYoloObb reads 4-corner lines (9 or 10 values). Fails with the file and line on a wrong value count, a class
// that is not a non-negative integer (or not below `class_count` when that is > 0), a
// value that is not a finite number in [0, 1], or a box of zero size; with `lenient` the
// line is left out and listed.
struct ParsedYoloLabel {
  std::vector<ParsedYoloObject> objects;
  std::vector<Error> skipped;
};
Result<ParsedYoloLabel> ParseYoloLabel(std::string_view text, const std::string& file, Format format, int width,
                                       int height, int class_count, bool lenient);

// The label file of `sample` (size known) whose objects hold what `format` holds;
// `class_index` maps category ids to YOLO class indices. Coordinates outside the image are
// clipped to it and boxes left without a size dropped (both counted).
std::string FormatYoloLabel(const Sample& sample, const std::map<int, int>& class_index, Format format,
                            Report& report);

// Registry entries (formats/registry.h). The three variants share the layout; a detector
// scores the variant whose lines the label files hold.
int DetectYolo(const std::filesystem::path& path);
int DetectYoloSeg(const std::filesystem::path& path);
int DetectYoloObb(const std::filesystem::path& path);
Result<Dataset> ReadYolo(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<Dataset> ReadYoloSeg(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<Dataset> ReadYoloObb(const std::filesystem::path& path, const ReadOptions& options, Report& report);
// Writes the variant WriteOptions::format names.
Result<std::unique_ptr<SampleSource>> OpenYoloSource(const std::filesystem::path& path, const ReadOptions& options,
                                                     Report& report);
Result<std::unique_ptr<SampleSource>> OpenYoloSegSource(const std::filesystem::path& path, const ReadOptions& options,
                                                        Report& report);
Result<std::unique_ptr<SampleSource>> OpenYoloObbSource(const std::filesystem::path& path, const ReadOptions& options,
                                                        Report& report);
Result<std::unique_ptr<SampleSink>> OpenYoloSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                 const WriteOptions& options);
Result<std::vector<ImagePlacement>> WriteYolo(const Dataset& dataset, const WriteTarget& target,
                                              const WriteOptions& options, Report& report);
Capabilities YoloCapabilities();
Capabilities YoloSegCapabilities();
Capabilities YoloObbCapabilities();

}  // namespace graspkit::formats
