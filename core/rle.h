// SPDX-License-Identifier: MIT
// Run-length masks (core/geometry.h Mask), COCO-compatible: column-major counts,
// pycocotools' compressed string form, and pycocotools' polygon rasterisation, so that
// masks and areas made here equal what pycocotools makes of the same polygons.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/error.h"
#include "core/geometry.h"

namespace graspkit::rle {

// From a dense single-channel 8-bit image, nonzero = inside.
Mask Encode(const cv::Mat& binary);
// To a dense CV_8U image of 0 and 1.
cv::Mat Decode(const Mask& mask);

// pycocotools' compressed `counts` string (its LEB128-like 6-bit code with deltas).
std::string Compress(const Mask& mask);
// Fails on a string that is not such a code or whose counts do not add up to h * w.
Result<Mask> Decompress(const std::string& counts, int height, int width);
// Checks that counts add up to height * width.
Status Validate(const Mask& mask);

// Pixel count.
double Area(const Mask& mask);
// Extent of the mask's pixels [x0, x1) x [y0, y1) as pycocotools' toBbox gives it.
Box BoundingBox(const Mask& mask);

// One polygon ring rasterised exactly as pycocotools' frPoly (5x upsampled boundary):
// the convention graspkit uses for every polygon-to-mask conversion. A polygon with
// several rings is the union of its rings (pycocotools' merge).
Mask FromRing(const std::vector<Point>& ring, int height, int width);
Mask FromPolygon(const Polygon& polygon, int height, int width);
// A box as pycocotools frBbox does it (the box's 4-corner polygon through frPoly).
Mask FromBox(const Box& box, int height, int width);

// Union or intersection of masks of equal size.
enum class MergeOp { kUnion, kIntersection };
Mask Merge(const std::vector<Mask>& masks, MergeOp op);
// Intersection pixel count of two equal-size masks, in O(runs).
double IntersectionArea(const Mask& a, const Mask& b);

// Outer boundaries of a mask as polygons (OpenCV contours, pixel-corner vertices), one
// ring per connected part; lossy for masks with holes (holes are filled).
Polygon ToPolygon(const Mask& mask);

}  // namespace graspkit::rle
