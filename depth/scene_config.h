// SPDX-License-Identifier: MIT
// What a rendered RGB-D scene set is: the camera and its pose above a table in the robot
// base frame, the object classes (solid, size ranges, colour, grasp rule, whether they
// lie, whether they can be stacked), how many per scene, and the depth sensor's noise.
// Read from scenes.yaml; docs/depth.md lists every key. Lengths in metres, angles in
// degrees, colours as [r, g, b] 0..255.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "calib/camera.h"
#include "core/error.h"
#include "depth/depth_image.h"
#include "depth/grasp_rule.h"
#include "depth/solids.h"

namespace graspkit::depth {

struct Span {
  double lo = 0, hi = 0;
};

struct ObjectClass {
  std::string name;
  SolidKind shape = SolidKind::kBox;
  Span radius{0.03, 0.03}, radius_top{0.04, 0.04}, height{0.1, 0.1};  // metres
  Span length{0.1, 0.1}, width{0.06, 0.06};                           // box
  Span sphere_radius{0.07, 0.07};                                     // bowl
  Span handle_length{0.03, 0.03}, handle_width{0.015, 0.015};         // mug
  double lying_p = 0;        // cylinders: probability of lying on their side
  bool stackable = false;    // may be placed on top of a box
  double weight = 1;         // relative frequency
  std::array<int, 3> colour{180, 180, 180};
  int colour_jitter = 20;    // +- per channel
  GraspRuleKind rule = GraspRuleKind::kTop;
};

struct SensorNoise {
  bool enabled = false;        // false: clean depth (exact, then rounded by the encoding)
  // Axial noise sigma(z) = sigma_base_m + sigma_quad * (z - sigma_ref_m)^2, Nguyen et al.
  // 2012's fit for the Kinect: 1.2 mm near 0.4 m, 2.4 mm at 1.2 m.
  double sigma_base_m = 0.0012, sigma_quad = 0.0019, sigma_ref_m = 0.4;
  double baseline_m = 0.075;         // projector offset along the camera's +x (shadows; 0 = none)
  double disparity_step_px = 0.125;  // Kinect v1's sub-pixel disparity step (0 = no quantisation)
  double edge_threshold_m = 0.02;    // a depth jump this large between neighbours is an edge
  double edge_missing_p = 0.5;       // an edge pixel has no reading
  double flying_p = 0.25;            // an edge pixel reads a mix of the two sides (flying pixel)
  double dropout_p = 0.002;          // any pixel has no reading
};

struct SceneConfig {
  uint64_t seed = 0;
  calib::Camera camera;  // pinhole, OpenCV convention (centre of the top-left pixel at 0, 0)
  // The camera's pose: explicit, or looking from position_m at target_m with image_up
  // pointing up in the image.
  std::optional<Eigen::Isometry3d> base_from_camera;
  Eigen::Vector3d position_m{0.45, 0, 0.75}, target_m{0.45, 0, 0}, image_up{1, 0, 0};
  double table_z_m = 0;
  Eigen::Vector2d area_centre_m{0.45, 0}, area_size_m{0.36, 0.26};  // where objects are placed
  std::array<int, 3> table_colour{150, 140, 125};
  std::string table_texture;  // image tiled over the table, 1 px = texture_mm_per_px
  double texture_mm_per_px = 1.0;
  int objects_lo = 3, objects_hi = 6;
  double stack_p = 0.35;      // probability that a stackable object goes on a box
  int min_visible_px = 30;    // objects with fewer visible pixels are not labelled
  std::vector<ObjectClass> classes;
  SensorNoise noise;
  DepthEncoding encoding = DepthEncoding::kMillimetrePng16;
  std::string colour_format = "png";  // png | jpg
  std::string labels = "coco";        // any dataset format graspkit writes

  Eigen::Isometry3d BaseFromCamera() const;
  Status Validate() const;
};

// The sample configuration's classes: bottle, flashlight, pill_bottle (cylinders), box,
// cup, mug, bowl, each with its class rule.
std::vector<ObjectClass> DefaultClasses();

Result<SceneConfig> ParseSceneConfig(const std::string& yaml, const std::string& path);
Result<SceneConfig> ReadSceneConfig(const std::filesystem::path& path);
// Every key with its effective value, readable by ParseSceneConfig.
nlohmann::ordered_json SceneConfigJson(const SceneConfig& config);

}  // namespace graspkit::depth
