// SPDX-License-Identifier: MIT
#include "depth/object_region.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/rle.h"

namespace graspkit::depth {

namespace {

// The mask's pixels in row-major order (so that depth and rays are read along rows):
// column-major runs (even runs background, odd runs object) painted into their box, then
// read row by row.
void MaskPixels(const Mask& mask, std::vector<cv::Point>& pixels) {
  int x0 = INT32_MAX, x1 = -1, y0 = INT32_MAX, y1 = -1;
  int64_t index = 0;
  for (size_t i = 0; i < mask.counts.size(); ++i) {
    const int64_t run = mask.counts[i];
    if (i % 2 == 1 && run > 0) {
      const int c_first = static_cast<int>(index / mask.height), c_last = static_cast<int>((index + run - 1) / mask.height);
      x0 = std::min(x0, c_first), x1 = std::max(x1, c_last);
      // A run spanning columns covers whole rows in between.
      const int r_first = c_first == c_last ? static_cast<int>(index % mask.height) : 0;
      const int r_last = c_first == c_last ? static_cast<int>((index + run - 1) % mask.height) : mask.height - 1;
      y0 = std::min(y0, r_first), y1 = std::max(y1, r_last);
    }
    index += run;
  }
  if (x1 < 0) return;
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<uint8_t> on(static_cast<size_t>(w) * h, 0);
  index = 0;
  for (size_t i = 0; i < mask.counts.size(); ++i) {
    const int64_t run = mask.counts[i];
    if (i % 2 == 1)
      for (int64_t k = index; k < index + run; ++k)
        on[static_cast<size_t>(k % mask.height - y0) * w + (k / mask.height - x0)] = 1;
    index += run;
  }
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (on[static_cast<size_t>(r) * w + c]) pixels.emplace_back(x0 + c, y0 + r);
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
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) region.pixels.emplace_back(c, r);
  } else if (const auto* rbox = std::get_if<RotatedBox>(&geometry)) {
    const double ca = std::cos(rbox->angle_rad), sa = std::sin(rbox->angle_rad);
    const double reach = std::hypot(rbox->w, rbox->h) / 2;
    int c0, c1, r0, r1;
    CentreRange(rbox->cx - reach, rbox->cx + reach, width, c0, c1);
    CentreRange(rbox->cy - reach, rbox->cy + reach, height, r0, r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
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
