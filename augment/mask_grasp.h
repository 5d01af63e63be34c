// SPDX-License-Identifier: MIT
// The grasp label of mask sequences, defined from a mask's second moments
// (docs/synthesis.md "Grasp label"): the fingers meet at the centroid and close across
// the mask's long (major) axis, i.e. along its minor axis.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/geometry.h"

namespace graspkit::augment {

struct MomentGrasp {
  // Centre: the centroid of the mask's pixel squares. angle_rad: the minor axis, the
  // direction the fingers close in (clockwise on screen, [-pi/2, pi/2)). opening: the
  // mask's width across its major axis, sqrt(12 * minor variance), exact for a
  // rectangle. jaw: 0 (not defined by a mask).
  Grasp grasp;
  // sqrt(major / minor variance): 1 for a disc or a square, where the angle is arbitrary.
  double elongation = 1;
};

// `bits` (CV_8U, nonzero = inside) with its top-left corner at `origin` in the frame the
// grasp is given in. Empty mask: nullopt.
std::optional<MomentGrasp> GraspFromMask(const cv::Mat& bits, Point origin = {0, 0});

// The grasp of every label 1..count of `labels` (CV_8U, pixel = label, 0 = none) in one
// pass: element v is GraspFromMask(labels == v) (nullopt for an absent label); element 0
// is unused. Origin at the image's top-left corner.
std::vector<std::optional<MomentGrasp>> GraspsFromLabels(const cv::Mat& labels, int count);

}  // namespace graspkit::augment
