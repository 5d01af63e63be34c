// SPDX-License-Identifier: MIT
// One object's grasp from its pixels and a registered depth image (docs/depth.md
// "Grasps from depth" has each step and why):
//
// 1. the depth pixels of the region (mask, polygon or box) deprojected to 3-D, missing
//    readings skipped; points within 5 mm of the table dropped (a box region holds table);
// 2. the upper surface: points within band_m of the top (the 99th percentile of height
//    above the table, so that a few noisy readings do not set it); its face: the band's
//    interior, away from the walls that dip into the band at its edge; none for a rim;
// 3. the face's normal and curvature by PCA (PCL's NormalEstimation definitions);
// 4. the class rule's point (grasp_rule.h): a face's outline centre (its convex hull in
//    the table plane, which neither an oblique view's denser near side nor an object on
//    top moves) at the peak of its height profile, a rim's circle, a handle's quarter;
//    its approach, the gripper's closing direction (across the face's main axis, across
//    a rotated box, radially across a rim) and the opening width (the extent along it).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "depth/camera_rays.h"
#include "depth/grasp_rule.h"
#include "depth/table_plane.h"

namespace graspkit::depth {

struct ObjectRegion {
  // (col, row) of the pixels whose centres are inside. Any order works; row-major (as
  // RegionOf gives them) is the fast one: depth is read four pixels at a time along rows.
  std::vector<cv::Point> pixels;
  std::optional<double> closing_angle_rad;  // from a rotated box: across its long side, image frame
};

struct GraspEstimate {
  bool found = false;
  std::string why_not;  // when not found
  int points = 0;       // valid depth points of the object
  int surface_points = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // graspkit pixel frame
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // camera frame, metres
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d closing = Eigen::Vector3d::Zero();  // unit, camera frame, in the table plane
  double curvature = 0;
  double yaw_rad = 0;      // the closing direction in the image, graspkit's grasp angle
  double width_m = 0;
  double top_height_m = 0;
  double mean_height_m = 0, height_spread_m = 0;  // of the upper surface, above the table
  double mean_depth_m = 0;                        // of the upper surface, camera z
  double low_height_m = 0;                        // 5th percentile of the object's heights
  std::vector<float> heights;                     // per region pixel (NaN without a point), for support reasoning
};

// `toward_camera` is the point the rim rule's nearest point is measured to (the robot
// base's origin in the camera frame when known, else the camera's foot on the table).
GraspEstimate EstimateGrasp(const cv::Mat& depth_m, const CameraRays& rays, const ObjectRegion& region,
                            const TablePlane& table, GraspRuleKind rule, const RuleSet& rules,
                            const Eigen::Vector3d& toward);

}  // namespace graspkit::depth
