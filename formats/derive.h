// SPDX-License-Identifier: MIT
// What each format can hold, and how a dataset is brought down to it before writing:
// every object gets the most precise geometry the format stores, every lossy step is
// counted in the Report ("31 polygons written as boxes (enclosing)"), and fields the
// format cannot carry are cleared and counted ("4 difficult flags dropped (not
// representable in YOLO)"). Writers then only see what they can write.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/report.h"
#include "formats/format.h"

namespace graspkit::formats {

// Attribute keys of the form "<format>:<key>" ("labelme:shape_type") are hints one format
// leaves for its own writer; other formats skip them without counting a loss.
bool IsPrivateHintKey(const std::string& key);

// The name reports use for a format ("VOC", "roLabelImg", "LabelMe", "YOLO-OBB").
const char* DisplayName(Format format);

struct Capabilities {
  std::vector<GeometryKind> geometry;  // kinds stored as they are
  int polygon_max_rings = 0;           // 0 = any number of rings per object
  int polygon_vertices = 0;            // 0 = any; 4 = quadrilaterals only (DOTA)
  bool difficult = false;
  bool truncated = false;
  bool occluded = false;
  bool iscrowd = false;
  bool group_id = false;
  bool track_id = false;
  bool score = false;
  bool keypoints = false;          // Object::keypoints
  bool grasps = false;             // Object::grasps
  bool object_attributes = false;  // Object::attributes
  bool sample_attributes = false;  // Sample::attributes
  bool dataset_attributes = false;
  bool category_attributes = false;  // Category::supercategory and attributes
  bool unused_categories = false;    // categories no object uses (COCO lists them)
  bool splits = false;               // Sample::split
  bool image_data = false;           // Sample::embedded_image can be written inside labels
  bool bbox = false;                 // Object::bbox is stored beside the geometry (COCO's bbox)
  // Kinds that may be rasterised into masks (when masks are held); empty: every kind.
  std::vector<GeometryKind> mask_sources;
  // A rasterised object keeps its exact enclosing box as Object::bbox (VOC writes the box
  // into the XML and the mask into SegmentationObject).
  bool mask_keeps_box = false;
  // Masks share one label image (VOC's SegmentationObject): a pixel belongs to one object,
  // a later object's mask covers an earlier one's.
  bool masks_exclusive = false;

  bool Holds(GeometryKind kind) const;
  // Whether `geometry` can be stored as it is (kind and polygon limits).
  bool Holds(const Geometry& geometry) const;
};

// The vertex count used when a circle must become a polygon.
inline constexpr int kCirclePolygonVertices = 32;

// The most precise geometry `caps` holds for `object` in `sample` (whose size enables
// rasterising), or nullopt when there is none (polylines and point sets in a box-only
// format). Counts the derivation in `report` unless it is the object's own geometry.
// `format` names the target in messages ("VOC").
std::optional<Geometry> DeriveGeometry(const Object& object, const Sample& sample, const Capabilities& caps,
                                       const std::string& format, Report& report);

// Whether `dataset` already holds only what `caps` can represent for `format` (no other
// format's hints either): PrepareForWrite would change nothing.
bool FitsAlready(const Dataset& dataset, const Capabilities& caps, Format format);

// A copy of `dataset` holding only what `caps` can represent for `format`, every change
// counted; other formats' private hints are removed.
Dataset PrepareForWrite(const Dataset& dataset, const Capabilities& caps, Format format, Report& report);

// PrepareForWrite in parts, for a writer given one sample at a time: the dataset without
// its samples (categories all kept: which go unused is not known yet), and one sample.
Dataset PrepareHeader(const Dataset& dataset, const Capabilities& caps, Format format, Report& report);
Sample PrepareSample(const Sample& sample, const Capabilities& caps, Format format, Report& report);

// Joins the rings of a multi-part polygon into one ring with zero-width bridges between
// the closest vertices of consecutive rings (Ultralytics' merge of COCO segments). The
// area covered is unchanged.
std::vector<Point> BridgeRings(const Polygon& polygon);

}  // namespace graspkit::formats
