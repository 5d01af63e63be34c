// SPDX-License-Identifier: MIT
// LabelMe JSON (wkentaro/labelme), one file per image; coordinates are continuous pixel
// coordinates (graspkit's frame as they stand).
//
// Shapes: rectangle (2 corners, any order) -> Box; polygon (>= 3 points) -> Polygon;
// oriented_rectangle (4 corners) -> RotatedBox (a 4-point polygon when the corners are
// not a rectangle); circle (centre, rim point) -> Circle; line / linestrip -> Polyline;
// point / points -> PointSet; mask (top-left and inclusive bottom-right corners + a
// base64 PNG of the cropped patch) -> Mask over the whole image. A missing shape_type
// (labelme 3) is a polygon.
//
// group_id: area shapes (all but lines and points) with the same (label, group_id) are
// one instance: a Polygon with one ring per shape (rectangles and oriented rectangles
// exactly, circles as 32-gons, counted), or a Mask when masks are involved. Lines and
// points keep their group_id as a field. On writing, a multi-ring polygon becomes one
// shape per ring sharing a group_id (a fresh one when the object had none).
//
// Kept: image flags and unknown top-level keys (sample attributes), shape flags
// (difficult/truncated/occluded/iscrowd become the object's flags), description and
// unknown shape keys (object attributes), version. graspkit also writes and reads
// "split" (top level), "score" and "track_id" (shapes) when set.
//
// imageData (base64 of the image file) is decoded into Sample::embedded_image and
// written back with WriteOptions::embed_image_data. imageHeight/imageWidth are checked
// against the embedded image, or the image file when present: a mismatch is an error
// (with lenient, the image's size is used and counted).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"

namespace graspkit::formats {

struct ParsedLabelMe {
  Sample sample;  // image_path relative to the JSON file's folder; category_id not yet set
  std::vector<std::string> class_names;  // the label of each object
  std::vector<std::string> wheres;       // the JSON path of each object's (first) shape
  std::vector<Error> skipped;            // lenient: bad shapes left out
};

// Parses one LabelMe file; `path` names it in errors. Checks the image size against the
// embedded image or, when `image_dir` holds the image, the image file.
Result<ParsedLabelMe> ParseLabelMe(const std::string& bytes, const std::string& path,
                                   const std::filesystem::path& image_dir, bool lenient, Report& report);

// Registry entry (formats/registry.h).
int DetectLabelMe(const std::filesystem::path& path);
Result<Dataset> ReadLabelMe(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteLabelMe(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions& options, Report& report);
Result<std::unique_ptr<SampleSource>> OpenLabelMeSource(const std::filesystem::path& path, const ReadOptions& options,
                                                        Report& report);
Result<std::unique_ptr<SampleSink>> OpenLabelMeSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                    const WriteOptions& options);
Capabilities LabelMeCapabilities();

}  // namespace graspkit::formats
