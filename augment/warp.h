// SPDX-License-Identifier: MIT
// One geometric transform = one 3x3 matrix applied identically to an image and to every
// geometry kind of a core::Object. This is the piece every synthesis in augment/ shares
// (augmentation pipelines, composite scenes, mask sequences).
//
// Frames: core/geometry.h's continuous pixel frame on both sides. Pixels are sampled at
// their centres: output pixel (i, j) takes the source colour at
// inverse(dst_from_src) * (i + 0.5, j + 0.5).
#pragma once

#include <opencv2/core/mat.hpp>

#include "augment/clip.h"
#include "augment/projective.h"
#include "core/dataset.h"
#include "core/report.h"

namespace graspkit::augment {

enum class Interpolation { kNearest, kLinear, kCubic, kArea };  // kArea: resizes only, else linear
enum class BorderMode { kConstant, kReflect, kReplicate, kWrap };

// What fills output pixels whose centres map outside the source image.
struct Border {
  BorderMode mode = BorderMode::kConstant;
  cv::Scalar fill = cv::Scalar::all(0);  // kConstant only; per channel, in image units
  bool operator==(const Border&) const = default;
};

// A map of a source canvas onto an output canvas of `size`. `region` is the convex part of
// the output that carries labels: shapes are clipped to it, and with a constant border
// the image is filled outside it. Usually the output canvas (Make), smaller when earlier
// fused steps cut the view (crop, then rotate).
struct Warp {
  Homography dst_from_src = Identity();
  cv::Size size;
  ConvexRegion region;

  static Warp Make(const Homography& dst_from_src, cv::Size size);
};

// The warped image. Axis-aligned maps (flips, whole-pixel shifts, crops, pads, resizes
// and letterboxes whose scaled size is whole) copy or resize pixels without a general
// warp; the result is the same as the general warp's up to interpolation rounding.
// With a constant border, pixels outside warp.region are set to border.fill.
cv::Mat WarpImage(const cv::Mat& src, const Warp& warp, Interpolation interpolation, const Border& border);
// Sets pixels whose centres lie outside `region` to `fill` (in place).
void FillOutside(cv::Mat& image, const ConvexRegion& region, const cv::Scalar& fill);

// How an object labelled only with an axis-aligned box follows a warp: the box enclosing
// its four mapped corners (kCorners, grows under rotation), or the box enclosing its
// inscribed ellipse mapped (kEllipse, as Albumentations' rotate_method="ellipse").
enum class BoxRule { kCorners, kEllipse };

struct ObjectWarpOptions {
  BoxRule box_rule = BoxRule::kCorners;
  int circle_vertices = 64;  // a circle that stops being one becomes this many-gon
};

struct WarpedObject {
  Object object;
  // Share of the mapped shape inside warp.region: area for areal kinds, length for
  // polylines, point count for point sets, 0 or 1 for grasps. 1 means uncut.
  double visibility = 0;
};

// Maps every geometry of `object` (geometry, bbox, area, keypoints, grasps) by `warp` and
// clips it to warp.region:
// - points, polygons and rotated boxes are mapped exactly. A rotated box that does not
//   stay a rectangle (shear, perspective, uneven scale) becomes its exact quadrilateral
//   polygon, and so does one cut by the region (its visible part, exactly; writers that
//   need a rectangle derive one and count it). Polygon rings keep their orientation on
//   screen and, under mirroring, their first edge (a DOTA quadrilateral stays clockwise,
//   head first).
// - masks are warped with nearest-neighbour sampling (mask_warp.h).
// - plain boxes follow options.box_rule, then are clipped.
// - grasps and keypoints move with the pixels: a grasp turns and mirrors with the object,
//   its opening scales with the map along its closing direction (unchanged by rotations
//   and flips); a grasp whose centre leaves the region is dropped, a keypoint that leaves
//   it becomes unlabelled (visibility 0, at 0,0).
// - bbox and area, when present, are re-derived from the new geometry.
// Lossy steps are counted in `report`.
WarpedObject WarpObject(const Object& object, const Warp& warp, const ObjectWarpOptions& options, Report& report);

// One grasp mapped by `h` (no clipping).
Grasp WarpGrasp(const Grasp& grasp, const Homography& h);

}  // namespace graspkit::augment
