// SPDX-License-Identifier: MIT
// The annotation model every format reads into and writes from. Images stay on disk: a
// Dataset holds paths and labels only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.h"

namespace graspkit {

// Everything a format carries that the model has no field for (LabelMe flags and
// description, VOC pose and unknown XML elements, COCO extra keys), kept with its JSON
// type so a writer that can hold it writes it back unchanged.
using Attributes = std::map<std::string, nlohmann::json>;

struct Category {
  int id = 0;                 // stable id: COCO's (possibly sparse) id, or 1.. in first-seen order
  std::string name;
  std::string supercategory;  // COCO only; empty elsewhere
  Attributes attributes;
  bool operator==(const Category&) const = default;
};

struct Object {
  int category_id = 0;
  Geometry geometry;  // the most precise geometry the object was labelled with

  // Figures some formats store beside the geometry (COCO bbox and area). Carried as given,
  // never silently recomputed; empty when the format has none.
  std::optional<Box> bbox;
  std::optional<double> area;
  std::optional<PointSet> keypoints;  // COCO keypoints of this object
  std::vector<Grasp> grasps;          // grasps derived for or labelled on this object

  bool difficult = false;
  bool truncated = false;
  bool occluded = false;
  bool iscrowd = false;
  std::optional<int> group_id;
  std::optional<int> track_id;
  std::optional<double> score;  // detections only
  Attributes attributes;

  bool operator==(const Object&) const = default;
};

struct Sample {
  std::string image_path;  // relative to Dataset::root, '/'-separated
  int width = 0;           // 0 = unknown
  int height = 0;
  int channels = 0;        // 0 = unknown
  std::string split;       // "train", "val", ...; empty = none
  std::optional<int64_t> source_id;  // the id the source format gave the image (COCO)
  std::string embedded_image;        // image file bytes carried inside the label (LabelMe imageData)
  std::vector<Object> objects;
  Attributes attributes;

  // The file stem of image_path ("a/b/000123.jpg" -> "000123"): how formats and the
  // evaluator match labels, detections and images.
  std::string Stem() const;
  bool operator==(const Sample&) const = default;
};

struct Dataset {
  std::filesystem::path root;  // folder image paths are relative to
  std::vector<Category> categories;
  std::vector<Sample> samples;
  Attributes attributes;  // dataset-level extras (COCO info and licenses, YOLO data.yaml keys)

  // Category lookups; nullptr when absent.
  const Category* FindCategory(int id) const;
  const Category* FindCategory(const std::string& name) const;
  // Returns the id of `name`, adding it with the next free id (max + 1, from 1) if new.
  int AddCategory(const std::string& name);
  // Name of category `id`, or "#<id>" for an id no category has.
  std::string CategoryName(int id) const;
  size_t ObjectCount() const;
};

}  // namespace graspkit
