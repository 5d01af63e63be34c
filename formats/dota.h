// SPDX-License-Identifier: MIT
// DOTA (CAPTAIN-WHU/DOTA_devkit) label files and Task1 detection files.
//
// Label file labelTxt/<image id>.txt: optional header lines "imagesource:<text>" and
// "gsd:<text>" (kept as the sample attributes "imagesource" and "gsd", their text as
// written, and written back first), then one object per line:
//   x1 y1 x2 y2 x3 y3 x4 y4 <class> [<difficult>]
// Coordinates are pixels in graspkit's frame (no shift). The quadrilateral is a one-ring
// Polygon in the file's vertex order (clockwise, first vertex = the object's head), never
// reordered. difficult: 0, 1, or 2 (DOTA_devkit's split tool: cut by a patch border); 1
// and 2 set Object::difficult, 2 is remembered in the hint "dota:difficult" so that DOTA
// writes it back. A missing difficult column means 0; lines are always written with it.
// Coordinates are written in their shortest exact form (2753, not 2753.0).
//
// Task1 file Task1_<class>.txt: one detection per line,
//   <image id> <score> x1 y1 x2 y2 x3 y3 x4 y4
// where the image id is the stem of the image's file name.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "formats/detections.h"
#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"

namespace graspkit::formats {

struct ParsedDotaObject {
  Object object;  // category_id not yet set
  std::string class_name;
  int line = 0;
};

struct ParsedDotaLabel {
  Attributes attributes;  // imagesource, gsd
  std::vector<ParsedDotaObject> objects;
  std::vector<Error> skipped;  // lenient: bad lines left out
};

// Parses one label file. A line that is not a header and has not 9 or 10 fields, a
// coordinate that is not a finite number, or a difficult other than 0/1/2 fails with
// `file` and the line number (with `lenient`: the line is left out and listed).
Result<ParsedDotaLabel> ParseDotaLabel(std::string_view text, const std::string& file, bool lenient);

// The label file of `sample`, whose objects are 4-vertex one-ring polygons (as
// PrepareForWrite leaves them for DotaCapabilities()). Class names with blanks are written
// with '-' in their place (counted).
std::string FormatDotaLabel(const Sample& sample, const Dataset& dataset, Report& report);

// Registry entry (formats/registry.h). Layout:
//   <root>/labelTxt/<id>.txt + <root>/images/<id>.<ext>          (no splits)
//   <root>/<split>/labelTxt/... + <root>/<split>/images/...       (DOTA's train/val/test)
// A single label file, or a folder of label files, is read too; image sizes come from the
// image files (0 when an image is absent, counted).
int DetectDota(const std::filesystem::path& path);
Result<Dataset> ReadDota(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteDota(const Dataset& dataset, const WriteTarget& target,
                                              const WriteOptions& options, Report& report);
Result<std::unique_ptr<SampleSource>> OpenDotaSource(const std::filesystem::path& path, const ReadOptions& options,
                                                     Report& report);
Result<std::unique_ptr<SampleSink>> OpenDotaSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                 const WriteOptions& options);
Capabilities DotaCapabilities();

// Reads Task1 detections: `path` is a folder of Task1_<class>.txt files or one such file.
// Classes must be categories of `truth` (by name) and image ids stems of its samples;
// shapes are the quadrilaterals (Polygon), boxes their enclosing boxes. Files are read in
// name order, lines in file order. Bad lines fail with file and line unless
// options.lenient.
Result<DetectionTable> ReadDotaTask1(const std::filesystem::path& path, const Dataset& truth,
                                     const ReadOptions& options, Report& report);
// The same as a Dataset shaped like `truth` (DetectionTable::ToDataset).
Result<Dataset> ReadDotaTask1Dataset(const std::filesystem::path& path, const Dataset& truth,
                                     const ReadOptions& options, Report& report);
// Writes one Task1_<class>.txt per class that has detections (empty files upset the DOTA
// server) into the folder `folder` (created). Objects without a score are counted and left
// out; other geometry becomes a quadrilateral as for the label files (counted).
Status WriteDotaTask1(const Dataset& detections, const std::filesystem::path& folder, Report& report);

}  // namespace graspkit::formats
