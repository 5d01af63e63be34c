// SPDX-License-Identifier: MIT
// Drawing annotated objects on an image with OpenCV: every geometry kind, fixed class
// colours, ground truth and detections in different line styles. Coordinates are in the
// pixel frame of core/geometry.h (pixel (i, j) covers [i, i+1) x [j, j+1)); drawing is
// sub-pixel (OpenCV shift) so lines sit where the geometry is.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/dataset.h"

namespace graspkit::annotate {

// The colour (BGR) of the class at `class_index` (position in the dataset's category
// list): a fixed 20-colour palette, repeating after 20 classes, the same on every run.
cv::Scalar ClassColour(int class_index);

struct RenderStyle {
  enum class Line { kSolid, kDashed };
  Line line = Line::kSolid;
  int thickness = 2;         // px, >= 1
  double fill_alpha = 0.4;   // masks: opacity of the fill in (0, 1]; 0 = outline only
  double font_scale = 0.5;   // OpenCV Hershey simplex scale for labels
};

// A style scaled to the image: lines about 1/300 of its short side (at least 2 px).
RenderStyle StyleFor(const cv::Mat& image);

// Draws the object's geometry and its grasps in `colour`, then `label` (empty = none)
// on a filled tag at the top-left of its bounding box. Rotated boxes and quadrilaterals
// mark their head edge (p0 -> p1) with a tick pointing outwards; grasps are drawn as the
// two-finger rectangle: thick finger plates, thin sides, and a double arrow along the
// closing direction. Track ids are appended to the label as "#id".
void RenderObject(cv::Mat& canvas, const Object& object, const cv::Scalar& colour, const RenderStyle& style,
                  const std::string& label);

// A filled tag with `text` whose top-left is at `at` (kept inside the canvas).
void RenderTag(cv::Mat& canvas, const std::string& text, cv::Point2d at, const cv::Scalar& colour,
               const RenderStyle& style);

// The line style legend drawn in the top-left corner when detections are shown.
void RenderLegend(cv::Mat& canvas, const RenderStyle& style);

}  // namespace graspkit::annotate
