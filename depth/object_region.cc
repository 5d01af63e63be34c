// SPDX-License-Identifier: MIT
#include "depth/object_region.h"

#include <cmath>

#include "core/rle.h"

namespace graspkit::depth {

namespace {

// Column-major runs: even runs are background, odd runs object.
void MaskPixels(const Mask& mask, std::vector<cv::Point>& pixels) {
  int64_t index = 0;
  for (size_t i = 0; i < mask.counts.size(); ++i) {
    const int64_t run = mask.counts[i];
    if (i % 2 == 1) {
      for (int64_t k = index; k < index + run; ++k)
        pixels.emplace_back(static_cast<int>(k / mask.height), static_cast<int>(k % mask.height));
    }
    index += run;
  }
}

// Pixels whose centres (i + 0.5) lie in [lo, hi].
void CentreRange(double lo, double hi, int size, int& first, int& last) {
  first = std::max(0, static_cast<int>(std::ceil(lo - 0.5)));
  last = std::min(size - 1, static_cast<int>(std::floor(hi - 0.5)));
}

}  // namespace

std::optional<ObjectRegion> RegionOf(const Geometry& geometry, int width, int height) {
  ObjectRegion region;
  if (const auto* mask = std::get_if<Mask>(&geometry)) {
    if (mask->width != width || mask->height != height) return std::nullopt;
    MaskPixels(*mask, region.pixels);
  } else if (const auto* polygon = std::get_if<Polygon>(&geometry)) {
    MaskPixels(rle::FromPolygon(*polygon, height, width), region.pixels);
  } else if (const auto* box = std::get_if<Box>(&geometry)) {
    int c0, c1, r0, r1;
    CentreRange(box->x0, box->x1, width, c0, c1);
    CentreRange(box->y0, box->y1, height, r0, r1);
    for (int c = c0; c <= c1; ++c)
      for (int r = r0; r <= r1; ++r) region.pixels.emplace_back(c, r);
  } else if (const auto* rbox = std::get_if<RotatedBox>(&geometry)) {
    const double ca = std::cos(rbox->angle_rad), sa = std::sin(rbox->angle_rad);
    const double reach = std::hypot(rbox->w, rbox->h) / 2;
    int c0, c1, r0, r1;
    CentreRange(rbox->cx - reach, rbox->cx + reach, width, c0, c1);
    CentreRange(rbox->cy - reach, rbox->cy + reach, height, r0, r1);
    for (int c = c0; c <= c1; ++c) {
      for (int r = r0; r <= r1; ++r) {
        const double dx = c + 0.5 - rbox->cx, dy = r + 0.5 - rbox->cy;
        // Into the box's frame: u along w (angle clockwise on screen), v along h.
        const double u = ca * dx + sa * dy, v = -sa * dx + ca * dy;
        if (std::abs(u) <= rbox->w / 2 && std::abs(v) <= rbox->h / 2) region.pixels.emplace_back(c, r);
      }
    }
    region.closing_angle_rad = rbox->angle_rad + M_PI / 2;
  } else {
    return std::nullopt;
  }
  return region;
}

}  // namespace graspkit::depth
