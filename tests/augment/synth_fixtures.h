// SPDX-License-Identifier: MIT
// Small sources for the synthesis tests: photos with one plain-coloured object each, cut
// out as polygons or masks, and plain backgrounds.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "augment/composite_background.h"
#include "augment/cutout.h"
#include "core/rle.h"

namespace graspkit::augment::testing {

// A star-shaped ring (alternating radii) centred at `c`, clockwise on screen.
inline std::vector<Point> Star(Point c, double r_out, double r_in, int points = 5) {
  std::vector<Point> ring;
  for (int i = 0; i < 2 * points; ++i) {
    const double a = i * std::numbers::pi / points;
    const double r = i % 2 ? r_in : r_out;
    ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return ring;
}

inline std::vector<Point> Rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// A grey 200 x 160 photo with the ring filled in `colour`.
inline cv::Mat PhotoWith(const std::vector<Point>& ring, cv::Scalar colour) {
  cv::Mat photo(160, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  const Mask mask = rle::FromRing(ring, photo.rows, photo.cols);
  photo.setTo(colour, rle::Decode(mask));
  return photo;
}

// A cutout of `ring` on its photo, as a polygon or (as_mask) as its pycocotools mask.
inline Cutout CutoutOf(const std::vector<Point>& ring, const std::string& class_name, cv::Scalar colour, bool as_mask = false,
                       int category_id = 1) {
  const cv::Mat photo = PhotoWith(ring, colour);
  Object object;
  object.category_id = category_id;
  object.geometry = as_mask ? Geometry(rle::FromRing(ring, photo.rows, photo.cols)) : Geometry(Polygon{{ring}});
  Report report;
  return *MakeCutout(photo, object, class_name, class_name + "#0", {}, report);
}

inline BackgroundSet PlainBackgrounds(const CompositeConfig& config, cv::Size size = {320, 240}, cv::Scalar colour = {0, 0, 0}) {
  return *BackgroundSet::FromImages({{"plain.png", cv::Mat(size, CV_8UC3, colour)}}, config);
}

inline double IoU(const cv::Mat& a, const cv::Mat& b) {
  const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni > 0 ? inter / uni : 1.0;
}

}  // namespace graspkit::augment::testing
