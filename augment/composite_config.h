// SPDX-License-Identifier: MIT
// What a composite scene is made of: how many objects, which classes, how each is
// placed, turned, scaled and coloured, how overlaps and occlusion are treated, and how
// pasted edges are blended. Read from composite.yaml (docs/synthesis.md lists every key).
// Angles in degrees, clockwise on screen; positions in output pixels.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "augment/params.h"
#include "core/error.h"
#include "core/geometry.h"

namespace graspkit::augment {

enum class OverlapPolicy { kAllow, kForbid, kMax };  // kMax: at most max_overlap
enum class OccludedPolicy { kDrop, kMark };         // objects below min_visible_fraction
enum class EdgeMode { kHard, kFeather, kBlur, kPoisson };
enum class PlacementRule { kCentre, kWhole };       // the centroid, or every pixel, inside a region
enum class LabelGeometry { kKeep, kMask, kPolygon };
enum class ImageEncoding { kJpeg, kPng };

// Photometric jitter of each pasted object (augment/photometric.h), applied with
// probability p; each factor drawn uniformly from its range.
struct ObjectJitter {
  double p = 0;                  // [0, 1]
  Range brightness{0, 0};        // added, in units of full scale, [-1, 1]
  Range contrast{1, 1};          // factor about the mean, [0, 10]
  Range hue_deg{0, 0};           // [-180, 180]
  Range saturation{1, 1};        // factor, [0, 10]
  Range value{1, 1};             // factor, [0, 10]
};

struct CompositeConfig {
  uint64_t seed = 0;
  cv::Size size{0, 0};           // output size; [0, 0] keeps each background's size, else backgrounds are resized to it
  Range objects{2, 4};           // objects per image, whole numbers, [0, 250]
  std::map<std::string, double> class_weights;  // class -> relative weight; empty = uniform over classes
  Range scale{1, 1};             // output px per source px, (0, 100]
  Range rotation_deg{-180, 180}; // [-360, 360]
  double hflip_p = 0.5;          // [0, 1]
  double vflip_p = 0;            // [0, 1]
  OverlapPolicy overlap = OverlapPolicy::kAllow;
  double max_overlap = 0.3;      // overlap = shared pixels / the smaller object's pixels, [0, 1]
  int placement_tries = 20;      // positions tried per object before it is left out, 1..1000
  PlacementRule placement = PlacementRule::kCentre;
  double min_visible_fraction = 0.2;  // below it an object is dropped or marked occluded, [0, 1]
  OccludedPolicy occluded = OccludedPolicy::kDrop;
  EdgeMode edge = EdgeMode::kHard;
  double feather_px = 3;         // feather: width of the inward alpha ramp, [0.5, 50]
  double blur_sigma_px = 1.5;    // blur: Gaussian sigma of the mask edge, [0.1, 20]
  ObjectJitter photometric;
  LabelGeometry label_geometry = LabelGeometry::kKeep;
  ImageEncoding encoding = ImageEncoding::kJpeg;
  int jpeg_quality = 95;         // 1..100
  // Background file name -> polygons (background pixel frame, before any resize) where
  // objects may land; a background without an entry takes its whole area.
  std::map<std::string, std::vector<std::vector<Point>>> regions;

  // Names the key, the value and the rule: "objects: both ends must be within [0, 250], got [-1, 3]".
  Status Validate() const;
};

// The configuration's scalar keys (everything but class_weights and regions), described
// for the YAML reader, Validate() and the effective-configuration writer.
ParamList CompositeParams(const CompositeConfig& config);

Result<CompositeConfig> ParseCompositeConfig(const std::string& yaml, const std::string& path);
Result<CompositeConfig> ReadCompositeConfig(const std::filesystem::path& path);
// The effective configuration (every key, defaults included), readable by ParseCompositeConfig.
std::string WriteCompositeConfig(const CompositeConfig& config);

const char* EdgeModeName(EdgeMode mode);

}  // namespace graspkit::augment
