// SPDX-License-Identifier: MIT
// Pick order for stacked objects, the sorting cell's rule with support reasoning: an
// object resting on another is picked before it; among the objects nothing rests on, the
// highest upper surface first, its mean height above the table lowered by its class's
// prior spread (key = mean height - prior_weight * prior_sigma: a class known to vary
// little in height is trusted more).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace graspkit::depth {

struct PickCandidate {
  int name = -1;            // how reasons and rests_on name it (an index of the caller's); -1 = its position
  bool found = false;       // has a grasp (objects without one are not ordered)
  double mean_height_m = 0;  // of the upper surface, above the table
  double top_height_m = 0;
  double low_height_m = 0;   // 5th percentile of the object's heights
  double prior_sigma_m = 0;
  const std::vector<cv::Point>* pixels = nullptr;
  const std::vector<float>* heights = nullptr;  // per pixel, NaN without a point
};

struct PickDecision {
  int order = 0;               // 1 = first; 0 = not ordered
  std::vector<int> rests_on;   // the names (PickCandidate::name) of the objects it rests on
  std::string reason;
};

// Pairs (a, b): object a rests on object b, judged from the image: their regions touch,
// a is higher than b along most of the shared border, and a's lowest points are not
// below b's top (so a is on b, not merely in front of it from an oblique view).
std::vector<std::pair<int, int>> FindSupports(const std::vector<PickCandidate>& objects, cv::Size image_size);

std::vector<PickDecision> OrderPicks(const std::vector<PickCandidate>& objects,
                                     const std::vector<std::pair<int, int>>& supports, double prior_weight);

}  // namespace graspkit::depth
