// SPDX-License-Identifier: MIT
#include "augment/mask_warp.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::augment {

cv::Mat DecodeRegion(const Mask& mask, cv::Rect roi) {
  roi &= cv::Rect(0, 0, mask.width, mask.height);
  cv::Mat out = cv::Mat::zeros(roi.height, roi.width, CV_8U);
  if (roi.empty()) return out;
  const int64_t h = mask.height;
  int64_t pos = 0;
  for (size_t i = 0; i < mask.counts.size(); ++i) {
    const int64_t start = pos, end = pos + mask.counts[i];
    pos = end;
    if (i % 2 == 0 || end == start) continue;  // even entries are 0-runs
    const int64_t first_col = std::max<int64_t>(start / h, roi.x);
    const int64_t last_col = std::min<int64_t>((end - 1) / h, roi.x + roi.width - 1);
    for (int64_t col = first_col; col <= last_col; ++col) {
      const int64_t r0 = std::max<int64_t>(col == start / h ? start % h : 0, roi.y);
      const int64_t r1 = std::min<int64_t>(col == (end - 1) / h ? (end - 1) % h : h - 1, roi.y + roi.height - 1);
      for (int64_t r = r0; r <= r1; ++r) out.at<uint8_t>(static_cast<int>(r - roi.y), static_cast<int>(col - roi.x)) = 1;
    }
  }
  return out;
}

Mask EncodePlaced(const cv::Mat& bits, cv::Point offset, int height, int width) {
  Mask mask{height, width, {}};
  uint8_t value = 0;
  uint32_t run = 0;
  auto push = [&](uint8_t v, uint32_t length) {
    if (length == 0) return;
    if (v == value) {
      run += length;
    } else {
      mask.counts.push_back(run);
      value = v;
      run = length;
    }
  };
  cv::Mat columns;  // bits transposed, so each source column is a contiguous row
  cv::transpose(bits, columns);
  const uint32_t above = static_cast<uint32_t>(offset.y);
  const uint32_t below = static_cast<uint32_t>(height - offset.y - bits.rows);
  for (int x = 0; x < width; ++x) {
    const int col = x - offset.x;
    if (col < 0 || col >= bits.cols) {
      push(0, static_cast<uint32_t>(height));
      continue;
    }
    push(0, above);
    const uint8_t* p = columns.ptr<uint8_t>(col);
    for (int r = 0; r < bits.rows; ++r) push(p[r] ? 1 : 0, 1);
    push(0, below);
  }
  mask.counts.push_back(run);
  return mask;
}

WarpedMask WarpMask(const Mask& mask, const Homography& dst_from_src, cv::Size size, const ConvexRegion& region) {
  WarpedMask out;
  out.mask = Mask{size.height, size.width, {static_cast<uint32_t>(size.area())}};
  const Box extent = rle::BoundingBox(mask);
  if (extent.Area() <= 0 || region.empty()) return out;
  const cv::Rect src_roi(static_cast<int>(extent.x0), static_cast<int>(extent.y0),
                         static_cast<int>(extent.Width()), static_cast<int>(extent.Height()));
  const std::array<Point, 4> corners = Corners(extent);
  const Box mapped = BoundingBox(Apply(dst_from_src, std::vector<Point>(corners.begin(), corners.end())));
  const cv::Rect canvas(0, 0, size.width, size.height);
  cv::Rect roi(static_cast<int>(std::floor(mapped.x0)) - 1, static_cast<int>(std::floor(mapped.y0)) - 1, 0, 0);
  roi.width = static_cast<int>(std::ceil(mapped.x1)) + 1 - roi.x;
  roi.height = static_cast<int>(std::ceil(mapped.y1)) + 1 - roi.y;
  // Warp the whole mapped extent when it is of sensible size, so the pixels falling off
  // the canvas are counted exactly; otherwise only the visible part, and estimate.
  const bool whole = static_cast<double>(roi.area()) <= 4.0 * canvas.area() + 65536.0;
  if (!whole) roi &= canvas;
  if (roi.empty()) return out;

  const cv::Mat bits = DecodeRegion(mask, src_roi);
  const Homography local = Translation(-roi.x, -roi.y) * dst_from_src * Translation(src_roi.x, src_roi.y);
  cv::Mat warped;
  const cv::Mat m(ToPixelIndexFrame(local));
  if (IsAffine(local)) {
    cv::warpAffine(bits, warped, m.rowRange(0, 2), roi.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  } else {
    cv::warpPerspective(bits, warped, m, roi.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  }
  const double mapped_px = cv::countNonZero(warped);

  const cv::Rect visible = roi & canvas;
  if (visible.empty()) {
    out.mapped_px = whole ? mapped_px : 0;
    return out;
  }
  cv::Mat kept = warped(visible - roi.tl()).clone();
  if (!CoversCanvas(region, size)) {
    kept &= RegionMask(region, visible);
  }
  out.kept_px = cv::countNonZero(kept);
  if (whole) {
    out.mapped_px = mapped_px;
  } else {
    // Area scales with the Jacobian's determinant; never below what is visibly kept.
    const Point centre{(extent.x0 + extent.x1) / 2, (extent.y0 + extent.y1) / 2};
    out.mapped_px = std::max(out.kept_px, rle::Area(mask) * std::abs(cv::determinant(Jacobian(dst_from_src, centre))));
  }
  out.mask = EncodePlaced(kept, visible.tl(), size.height, size.width);
  return out;
}

}  // namespace graspkit::augment
