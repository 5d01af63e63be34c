// SPDX-License-Identifier: MIT
// The image half of warp.h.
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "augment/warp.h"

namespace graspkit::augment {

namespace {

int ToOpenCv(BorderMode mode) {
  switch (mode) {
    case BorderMode::kConstant: return cv::BORDER_CONSTANT;
    case BorderMode::kReflect: return cv::BORDER_REFLECT_101;
    case BorderMode::kReplicate: return cv::BORDER_REPLICATE;
    case BorderMode::kWrap: return cv::BORDER_WRAP;
  }
  return cv::BORDER_CONSTANT;
}

int ToOpenCv(Interpolation interpolation, bool resize) {
  switch (interpolation) {
    // Plain INTER_NEAREST in cv::resize samples at pixel corners; _EXACT at centres.
    case Interpolation::kNearest: return resize ? cv::INTER_NEAREST_EXACT : cv::INTER_NEAREST;
    case Interpolation::kLinear: return cv::INTER_LINEAR;
    case Interpolation::kCubic: return cv::INTER_CUBIC;
    case Interpolation::kArea: return resize ? cv::INTER_AREA : cv::INTER_LINEAR;
  }
  return cv::INTER_LINEAR;
}

std::optional<int> WholeNumber(double v) {
  const double r = std::round(v);
  if (std::abs(v - r) > 1e-9) return std::nullopt;
  return static_cast<int>(r);
}

// x' = sx x + tx, y' = sy y + ty with |sx| W and |sy| H whole numbers and the shifts
// whole: resize, flip, then shift (crop or pad). Empty when the map is of another kind.
std::optional<cv::Mat> AxisAlignedWarp(const cv::Mat& src, const Homography& h, cv::Size size,
                                       Interpolation interpolation, const Border& border) {
  if (!IsAffine(h) || h(0, 1) != 0 || h(1, 0) != 0 || h(0, 0) == 0 || h(1, 1) == 0) return std::nullopt;
  const std::optional<int> scaled_w = WholeNumber(std::abs(h(0, 0)) * src.cols);
  const std::optional<int> scaled_h = WholeNumber(std::abs(h(1, 1)) * src.rows);
  if (!scaled_w || !scaled_h || *scaled_w <= 0 || *scaled_h <= 0) return std::nullopt;
  // After the resize and flip, x' = u + dx with u the resized (and flipped) column.
  const std::optional<int> dx = WholeNumber(h(0, 0) > 0 ? h(0, 2) : h(0, 2) - *scaled_w);
  const std::optional<int> dy = WholeNumber(h(1, 1) > 0 ? h(1, 2) : h(1, 2) - *scaled_h);
  if (!dx || !dy) return std::nullopt;

  cv::Mat work = src;
  if (*scaled_w != src.cols || *scaled_h != src.rows)
    cv::resize(src, work, cv::Size(*scaled_w, *scaled_h), 0, 0, ToOpenCv(interpolation, /*resize=*/true));
  if (h(0, 0) < 0 || h(1, 1) < 0) {
    cv::Mat flipped;
    cv::flip(work, flipped, h(0, 0) < 0 && h(1, 1) < 0 ? -1 : (h(0, 0) < 0 ? 1 : 0));
    work = flipped;
  }
  // Output column x shows work column x - dx.
  const cv::Rect wanted(-*dx, -*dy, size.width, size.height);
  const cv::Rect have = wanted & cv::Rect(0, 0, work.cols, work.rows);
  if (have == wanted) return work.data == src.data ? work(wanted).clone() : work(wanted);
  cv::Mat out;
  if (have.empty()) {
    if (border.mode != BorderMode::kConstant) return std::nullopt;  // nothing to reflect from
    out.create(size, src.type());
    out.setTo(border.fill);
    return out;
  }
  if (border.mode != BorderMode::kConstant && have != cv::Rect(0, 0, work.cols, work.rows)) {
    return std::nullopt;  // reflecting a part differs from reflecting the whole: warp instead
  }
  cv::copyMakeBorder(work(have), out, have.y - wanted.y, wanted.br().y - have.br().y, have.x - wanted.x,
                     wanted.br().x - have.br().x, ToOpenCv(border.mode), border.fill);
  return out;
}

}  // namespace

Warp Warp::Make(const Homography& dst_from_src, cv::Size size) { return {dst_from_src, size, CanvasRegion(size)}; }

cv::Mat WarpImage(const cv::Mat& src, const Warp& warp, Interpolation interpolation, const Border& border) {
  std::optional<cv::Mat> out = AxisAlignedWarp(src, warp.dst_from_src, warp.size, interpolation, border);
  if (!out) {
    out.emplace();
    const cv::Mat m(ToPixelIndexFrame(warp.dst_from_src));
    const int flags = ToOpenCv(interpolation, /*resize=*/false);
    if (IsAffine(warp.dst_from_src)) {
      cv::warpAffine(src, *out, m.rowRange(0, 2), warp.size, flags, ToOpenCv(border.mode), border.fill);
    } else {
      cv::warpPerspective(src, *out, m, warp.size, flags, ToOpenCv(border.mode), border.fill);
    }
  }
  if (border.mode == BorderMode::kConstant) FillOutside(*out, warp.region, border.fill);
  return *out;
}

void FillOutside(cv::Mat& image, const ConvexRegion& region, const cv::Scalar& fill) {
  if (CoversCanvas(region, image.size())) return;
  cv::Mat outside = RegionMask(region, cv::Rect(0, 0, image.cols, image.rows)) == 0;
  image.setTo(fill, outside);
}

}  // namespace graspkit::augment
