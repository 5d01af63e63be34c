// SPDX-License-Identifier: MIT
#include "calib/board_render.h"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/board_internal.h"
#include "core/error.h"

namespace graspkit::calib {
namespace {

// Board metres to texture pixels for a texture whose pixel (0, 0) covers the board point
// (origin_x, origin_y) (OpenCV's pixel centres, hence the -0.5).
Eigen::Matrix3d Scale(double ppm, double origin_x, double origin_y) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(0, 0) = m(1, 1) = ppm;
  m(0, 2) = -origin_x * ppm - 0.5;
  m(1, 2) = -origin_y * ppm - 0.5;
  return m;
}

BoardTexture DrawChessboard(const BoardSpec& spec, int square_px) {
  const int margin = 2 * square_px;  // one white square beyond the outer black squares
  BoardTexture out;
  out.image = cv::Mat((spec.rows + 1) * square_px + 2 * margin, (spec.cols + 1) * square_px + 2 * margin, CV_8U,
                      cv::Scalar(255));
  for (int r = 0; r <= spec.rows; ++r)
    for (int c = 0; c <= spec.cols; ++c)
      if ((r + c) % 2 == 0)
        out.image(cv::Rect(margin + c * square_px, margin + r * square_px, square_px, square_px)).setTo(0);
  // Inner corner (0, 0) is at the far corner of the first square, one square in.
  const double ppm = square_px / spec.square_m;
  out.texture_from_board = Scale(ppm, -(margin + square_px) / ppm, -(margin + square_px) / ppm);
  return out;
}

BoardTexture DrawCircles(const BoardSpec& spec, int spacing_px) {
  const std::vector<Eigen::Vector3d> centres = BoardPoints(spec);
  double max_x = 0, max_y = 0;
  for (const Eigen::Vector3d& p : centres) {
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  const double ppm = spacing_px / spec.square_m;
  const int margin = 2 * spacing_px;
  BoardTexture out;
  out.image = cv::Mat(static_cast<int>(std::lround(max_y * ppm)) + 2 * margin,
                      static_cast<int>(std::lround(max_x * ppm)) + 2 * margin, CV_8U, cv::Scalar(255));
  out.texture_from_board = Scale(ppm, -margin / ppm, -margin / ppm);
  const bool modified = spec.kind == BoardKind::kModifiedCircles;
  if (modified) {
    // z out of the printed face, y up the page: the big dot (the origin) at the bottom left.
    out.texture_from_board(1, 1) = -ppm;
    out.texture_from_board(1, 2) = margin + max_y * ppm;
  }
  constexpr int kShift = 4;
  for (size_t k = 0; k < centres.size(); ++k) {
    const Eigen::Vector3d& p = centres[k];
    const Eigen::Vector3d px = out.texture_from_board * Eigen::Vector3d(p.x(), p.y(), 1.0);
    const double diameter = !modified ? 0.6 : k == 0 ? kModifiedBigDot : kModifiedSmallDot;
    cv::circle(out.image, cv::Point(static_cast<int>(std::lround(px.x() * (1 << kShift))),
                                    static_cast<int>(std::lround(px.y() * (1 << kShift)))),
               static_cast<int>(std::lround(diameter / 2 * spacing_px * (1 << kShift))), cv::Scalar(0), cv::FILLED,
               cv::LINE_AA, kShift);
  }
  return out;
}

BoardTexture DrawCharuco(const BoardSpec& spec, int square_px) {
  // Drawn here rather than by CharucoBoard::draw, whose float arithmetic can shift squares
  // by a pixel: squares exactly on pixel edges (black where x and y have the same parity,
  // as OpenCV lays them out), and each marker warped onto its corners in board coordinates.
  const cv::Ptr<cv::aruco::CharucoBoard> board = MakeCharucoBoard(spec);
  const int margin = square_px;
  const double ppm = square_px / spec.square_m;
  BoardTexture out;
  out.image = cv::Mat(spec.rows * square_px + 2 * margin, spec.cols * square_px + 2 * margin, CV_8U, cv::Scalar(255));
  out.texture_from_board = Scale(ppm, -margin / ppm, -margin / ppm);
  for (int y = 0; y < spec.rows; ++y)
    for (int x = 0; x < spec.cols; ++x)
      if (x % 2 == y % 2) out.image(cv::Rect(margin + x * square_px, margin + y * square_px, square_px, square_px)).setTo(0);
  const int marker_px = std::max(16, static_cast<int>(std::lround(spec.marker_m * ppm)) * 4);
  for (size_t k = 0; k < board->ids.size(); ++k) {
    cv::Mat marker;
    cv::aruco::drawMarker(board->dictionary, board->ids[k], marker_px, marker, 1);
    const float e = static_cast<float>(marker_px) - 0.5f;
    const std::vector<cv::Point2f> from = {{-0.5f, -0.5f}, {e, -0.5f}, {e, e}, {-0.5f, e}};
    std::vector<cv::Point2f> to;
    for (const cv::Point3f& corner : board->objPoints[k]) {
      const Eigen::Vector3d p = out.texture_from_board * Eigen::Vector3d(corner.x, corner.y, 1.0);
      to.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    cv::Mat warped, mask;
    const cv::Mat h = cv::getPerspectiveTransform(from, to);
    cv::warpPerspective(marker, warped, h, out.image.size(), cv::INTER_AREA);
    cv::warpPerspective(cv::Mat(marker.size(), CV_8U, cv::Scalar(255)), mask, h, out.image.size(), cv::INTER_NEAREST);
    warped.copyTo(out.image, mask);
  }
  return out;
}

}  // namespace

BoardTexture DrawBoard(const BoardSpec& spec, double pixels_per_m) {
  const int square_px = std::max(8, static_cast<int>(std::lround(spec.square_m * pixels_per_m)));
  switch (spec.kind) {
    case BoardKind::kChessboard:
      return DrawChessboard(spec, square_px);
    case BoardKind::kCircles:
    case BoardKind::kAsymmetricCircles:
    case BoardKind::kModifiedCircles:
      return DrawCircles(spec, square_px);
    case BoardKind::kCharuco:
      return DrawCharuco(spec, square_px);
  }
  return {};
}

cv::Mat RenderView(const BoardTexture& texture, const Camera& camera, const Rigid& camera_from_board, int background) {
  constexpr double kSuper = 2.0;
  // Image pixels of a board point (x, y, 0): K [r1 r2 t] (x, y, 1); at 2x, K scales about
  // OpenCV's pixel centres.
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  k(0, 0) = camera.fx * kSuper;
  k(1, 1) = camera.fy * kSuper;
  k(0, 2) = (camera.cx + 0.5) * kSuper - 0.5;
  k(1, 2) = (camera.cy + 0.5) * kSuper - 0.5;
  Eigen::Matrix3d rt;
  rt.col(0) = camera_from_board.linear().col(0);
  rt.col(1) = camera_from_board.linear().col(1);
  rt.col(2) = camera_from_board.translation();
  const Eigen::Matrix3d image_from_texture = k * rt * texture.texture_from_board.inverse();
  cv::Mat h(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h.at<double>(r, c) = image_from_texture(r, c);
  cv::Mat big, ideal;
  const cv::Size size(camera.width, camera.height);
  cv::warpPerspective(texture.image, big, h, cv::Size(size.width * 2, size.height * 2), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(background));
  cv::resize(big, ideal, size, 0, 0, cv::INTER_AREA);
  bool distorted = false;
  for (double d : camera.distortion) distorted = distorted || d != 0;
  if (!distorted) return ideal;
  // For every pixel of the distorted image, where it lies in the ideal one.
  std::vector<cv::Point2f> grid, ideal_points;
  grid.reserve(size.area());
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) grid.emplace_back(static_cast<float>(x), static_cast<float>(y));
  if (camera.model == CameraModel::kPinhole) {
    cv::undistortPoints(grid, ideal_points, camera.K(), camera.Distortion(), cv::noArray(), camera.K());
  } else {
    cv::fisheye::undistortPoints(grid, ideal_points, camera.K(), camera.Distortion(), cv::noArray(), camera.K());
  }
  cv::Mat map(size, CV_32FC2, ideal_points.data()), out;
  cv::remap(ideal, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(background));
  return out;
}

}  // namespace graspkit::calib
