// SPDX-License-Identifier: MIT
// Grasps drawn on the colour image (or on a picture of the depth when there is none):
// the grasp point, the gripper's jaws across the object, and the pick order.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace graspkit::depth {

struct DrawnGrasp {
  Eigen::Vector2d pixel, jaw_a, jaw_b;  // graspkit pixel frame
  int order = 0;                        // 0 = not ordered
  bool reachable = true;
  std::string label;
};

void DrawGrasps(cv::Mat& bgr, const std::vector<DrawnGrasp>& grasps);

// CV_8UC3 picture of a CV_32F depth image (near bright, far dark, no reading black).
cv::Mat DepthPicture(const cv::Mat& depth_m);

}  // namespace graspkit::depth
