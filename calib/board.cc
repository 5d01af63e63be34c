// SPDX-License-Identifier: MIT
#include "calib/board.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/board_internal.h"

namespace graspkit::calib {
namespace {

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t end = text.find(sep, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

bool ParseInt(const std::string& s, int& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool ParsePositive(const std::string& s, double& out) {
  try {
    size_t used = 0;
    out = std::stod(s, &used);
    return used == s.size() && out > 0 && std::isfinite(out);
  } catch (const std::exception&) {
    return false;
  }
}

const std::map<std::string, int>& Dictionaries() {
  static const std::map<std::string, int> names = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},       {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},     {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},       {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},     {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},       {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},     {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
      {"DICT_7X7_50", cv::aruco::DICT_7X7_50},       {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
      {"DICT_7X7_250", cv::aruco::DICT_7X7_250},     {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
      {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
  };
  return names;
}

}  // namespace

Result<BoardSpec> ParseBoardSpec(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return Fail(fmt::format("board spec '{}': {} (expected chessboard:COLSxROWS:SQUARE_M, "
                            "circles:COLSxROWS:SPACING_M[:asymmetric], "
                            "charuco:SQUARESXxSQUARESY:SQUARE_M:MARKER_M:DICT_NAME or "
                            "modified-circles:COLSxROWS:SPACING_M)",
                            text, why));
  };
  const std::vector<std::string> parts = Split(text, ':');
  BoardSpec spec;
  spec.text = text;
  const std::string& kind = parts[0];
  size_t expected_min = 3, expected_max = 3;
  if (kind == "chessboard") {
    spec.kind = BoardKind::kChessboard;
  } else if (kind == "circles") {
    spec.kind = BoardKind::kCircles;
    expected_max = 4;
  } else if (kind == "modified-circles") {
    spec.kind = BoardKind::kModifiedCircles;
  } else if (kind == "charuco") {
    spec.kind = BoardKind::kCharuco;
    expected_min = expected_max = 5;
  } else {
    return bad(fmt::format("unknown board kind '{}'", kind));
  }
  if (parts.size() < expected_min || parts.size() > expected_max)
    return bad(fmt::format("{} fields, a {} spec has {}", parts.size(), kind,
                           expected_min == expected_max ? std::to_string(expected_min)
                                                        : fmt::format("{} or {}", expected_min, expected_max)));
  const std::vector<std::string> size = Split(parts[1], 'x');
  if (size.size() != 2 || !ParseInt(size[0], spec.cols) || !ParseInt(size[1], spec.rows))
    return bad(fmt::format("size '{}' is not COLSxROWS", parts[1]));
  const int min_size = spec.kind == BoardKind::kCharuco ? 3 : 2;  // a 3 x 3 ChArUco board has 4 corners
  if (spec.cols < min_size || spec.rows < min_size || spec.cols * spec.rows < 6)
    return bad(fmt::format("size '{}' is too small", parts[1]));
  if (!ParsePositive(parts[2], spec.square_m))
    return bad(fmt::format("'{}' is not a positive length in metres", parts[2]));
  if (spec.kind == BoardKind::kCircles && parts.size() == 4) {
    if (parts[3] != "asymmetric") return bad(fmt::format("unknown circles option '{}'", parts[3]));
    spec.kind = BoardKind::kAsymmetricCircles;
  }
  if (spec.kind == BoardKind::kCharuco) {
    if (!ParsePositive(parts[3], spec.marker_m))
      return bad(fmt::format("'{}' is not a positive length in metres", parts[3]));
    if (spec.marker_m >= spec.square_m) return bad("the marker must be smaller than the square");
    if (!Dictionaries().count(parts[4])) return bad(fmt::format("unknown dictionary '{}'", parts[4]));
    spec.dictionary = parts[4];
    const int markers = (spec.cols * spec.rows) / 2;
    const int capacity = cv::aruco::getPredefinedDictionary(Dictionaries().at(parts[4]))->bytesList.rows;
    if (markers > capacity)
      return bad(fmt::format("{} needs {} markers, {} has {}", parts[1], markers, parts[4], capacity));
  }
  return spec;
}

cv::Ptr<cv::aruco::CharucoBoard> MakeCharucoBoard(const BoardSpec& spec) {
  return cv::aruco::CharucoBoard::create(spec.cols, spec.rows, static_cast<float>(spec.square_m),
                                         static_cast<float>(spec.marker_m),
                                         cv::aruco::getPredefinedDictionary(Dictionaries().at(spec.dictionary)));
}

std::vector<Eigen::Vector3d> BoardPoints(const BoardSpec& spec) {
  std::vector<Eigen::Vector3d> points;
  const double s = spec.square_m;
  switch (spec.kind) {
    case BoardKind::kChessboard:
    case BoardKind::kCircles:
    case BoardKind::kModifiedCircles:
      for (int i = 0; i < spec.rows; ++i)
        for (int j = 0; j < spec.cols; ++j) points.emplace_back(j * s, i * s, 0.0);
      break;
    case BoardKind::kAsymmetricCircles:
      for (int i = 0; i < spec.rows; ++i)
        for (int j = 0; j < spec.cols; ++j) points.emplace_back((2 * j + i % 2) * s, i * s, 0.0);
      break;
    case BoardKind::kCharuco:
      // OpenCV's CharucoBoard corner layout (id = y * (squaresX - 1) + x), in double.
      for (int y = 0; y < spec.rows - 1; ++y)
        for (int x = 0; x < spec.cols - 1; ++x) points.emplace_back((x + 1) * s, (y + 1) * s, 0.0);
      break;
  }
  return points;
}

int MinimumCorners(const BoardSpec& spec) {
  if (spec.kind == BoardKind::kCharuco) return std::min(6, (spec.cols - 1) * (spec.rows - 1));
  return spec.cols * spec.rows;
}

namespace {

BoardObservation FromPoints(const std::vector<cv::Point2f>& corners, const std::vector<int>& ids) {
  BoardObservation out;
  for (size_t k = 0; k < corners.size(); ++k) {
    out.ids.push_back(ids.empty() ? static_cast<int>(k) : ids[k]);
    out.pixels.emplace_back(corners[k].x, corners[k].y);
  }
  return out;
}

// OpenCV's contrib ChArUco interpolation (4.6 included) returns corners shifted by
// +0.5 px (opencv/opencv#25539, fixed upstream by PR #28380). cornerSubPix converges to
// the saddle point in absolute coordinates, so refining again removes the shift whatever
// the version. The window stays clear of the marker corners: they are
// (square - marker) / 2 * sqrt(2) squares away, measured with the local square size.
void RefineCharucoCorners(const BoardSpec& spec, const cv::Mat& gray, std::vector<cv::Point2f>& corners) {
  for (cv::Point2f& corner : corners) {
    double nearest = 1e9;
    for (const cv::Point2f& other : corners)
      if (&other != &corner) nearest = std::min(nearest, static_cast<double>(cv::norm(other - corner)));
    const double clear_px = nearest * (1.0 - spec.marker_m / spec.square_m) / 2.0 * std::sqrt(2.0);
    const int half = std::clamp(static_cast<int>(0.7 * clear_px), 2, 8);
    std::vector<cv::Point2f> one = {corner};
    cv::cornerSubPix(gray, one, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.001));
    corner = one[0];
  }
}

BoardObservation DetectCharuco(const BoardSpec& spec, const cv::Mat& gray) {
  const cv::Ptr<cv::aruco::CharucoBoard> board = MakeCharucoBoard(spec);
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  cv::aruco::detectMarkers(gray, board->dictionary, marker_corners, marker_ids, params, rejected);
  if (marker_ids.empty()) return {};
  cv::aruco::refineDetectedMarkers(gray, board, marker_corners, marker_ids, rejected);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, board, corners, ids);
  if (static_cast<int>(ids.size()) < MinimumCorners(spec)) return {};
  if (cv::aruco::testCharucoCornersCollinear(board, ids)) return {};
  RefineCharucoCorners(spec, gray, corners);
  return FromPoints(corners, ids);
}

// The modified circle grid: OpenCV finds the symmetric grid (in an order of its own), the
// largest of the four corner dots is the origin, and of its two grid directions x is the
// one from which y turns counter-clockwise as seen from the front (in image pixels, with
// v down, cross(x, y) < 0). A grid whose big dot is not the clearly largest corner dot is
// not found, nor a non-square grid seen mirrored (from behind); a square grid seen from
// behind (a transparent board) cannot be told from the front.
BoardObservation DetectModifiedCircles(const BoardSpec& spec, const cv::Mat& gray) {
  const cv::Ptr<cv::SimpleBlobDetector> blobs = cv::SimpleBlobDetector::create();
  std::vector<cv::Point2f> grid;
  int grid_cols = spec.cols, grid_rows = spec.rows;
  auto find = [&](int flags) {
    grid_cols = spec.cols, grid_rows = spec.rows;
    if (cv::findCirclesGrid(gray, cv::Size(spec.cols, spec.rows), grid, flags, blobs)) return true;
    std::swap(grid_cols, grid_rows);
    return spec.cols != spec.rows && cv::findCirclesGrid(gray, cv::Size(spec.rows, spec.cols), grid, flags, blobs);
  };
  // Clustering copes with the strong perspective the default grid search gives up on.
  if (!find(cv::CALIB_CB_SYMMETRIC_GRID) && !find(cv::CALIB_CB_SYMMETRIC_GRID | cv::CALIB_CB_CLUSTERING)) return {};
  std::vector<cv::KeyPoint> keypoints;
  blobs->detect(gray, keypoints);
  auto size_at = [&](const cv::Point2f& p) {
    double best = 1e18, size = 0;
    for (const cv::KeyPoint& k : keypoints) {
      const double d = cv::norm(k.pt - p);
      if (d < best) best = d, size = k.size;
    }
    return size;
  };
  auto at = [&](int r, int c) { return grid[r * grid_cols + c]; };
  // Each corner dot's size over its two grid neighbours' (at about the same depth, so
  // perspective cancels): about 1.6 for the big dot, 1 for the others.
  const int corner_r[4] = {0, 0, grid_rows - 1, grid_rows - 1}, corner_c[4] = {0, grid_cols - 1, 0, grid_cols - 1};
  double ratio[4];
  int origin = 0;
  for (int k = 0; k < 4; ++k) {
    const int r = corner_r[k], c = corner_c[k], dr = r == 0 ? 1 : -1, dc = c == 0 ? 1 : -1;
    const double neighbours = 0.5 * (size_at(at(r + dr, c)) + size_at(at(r, c + dc)));
    ratio[k] = neighbours > 0 ? size_at(at(r, c)) / neighbours : 0;
    if (ratio[k] > ratio[origin]) origin = k;
  }
  if (ratio[origin] < 1.25) return {};
  for (int k = 0; k < 4; ++k)
    if (k != origin && ratio[k] > 0.85 * ratio[origin]) return {};  // no clearly largest corner dot
  const int r0 = corner_r[origin], c0 = corner_c[origin];
  const int dr = r0 == 0 ? 1 : -1, dc = c0 == 0 ? 1 : -1;
  // Direction A walks along OpenCV's row (grid_cols dots), B along its column.
  const cv::Point2f a = at(r0, c0 + dc) - at(r0, c0), b = at(r0 + dr, c0) - at(r0, c0);
  // x = A (then y = B) when cross(A, B) < 0 and A has COLS dots; otherwise x = B.
  const bool x_is_a = (a.x * b.y - a.y * b.x) < 0;
  const int x_count = x_is_a ? grid_cols : grid_rows;
  if (x_count != spec.cols) return {};  // a non-square grid seen mirrored
  BoardObservation out;
  for (int i = 0; i < spec.rows; ++i)
    for (int j = 0; j < spec.cols; ++j) {
      const cv::Point2f p = x_is_a ? at(r0 + dr * i, c0 + dc * j) : at(r0 + dr * j, c0 + dc * i);
      out.ids.push_back(i * spec.cols + j);
      out.pixels.emplace_back(p.x, p.y);
    }
  return out;
}

}  // namespace

BoardObservation DetectBoard(const BoardSpec& spec, const cv::Mat& image) {
  cv::Mat gray = image;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  const cv::Size pattern(spec.cols, spec.rows);
  std::vector<cv::Point2f> corners;
  switch (spec.kind) {
    case BoardKind::kChessboard:
      // OpenCV's calibration sample: classic detector, then an 11 x 11 sub-pixel search.
      if (!cv::findChessboardCorners(gray, pattern, corners,
                                     cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        return {};
      cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
      return FromPoints(corners, {});
    case BoardKind::kCircles:
    case BoardKind::kAsymmetricCircles: {
      const int flags = spec.kind == BoardKind::kCircles ? cv::CALIB_CB_SYMMETRIC_GRID : cv::CALIB_CB_ASYMMETRIC_GRID;
      if (!cv::findCirclesGrid(gray, pattern, corners, flags)) return {};
      return FromPoints(corners, {});
    }
    case BoardKind::kCharuco:
      return DetectCharuco(spec, gray);
    case BoardKind::kModifiedCircles:
      return DetectModifiedCircles(spec, gray);
  }
  return {};
}

}  // namespace graspkit::calib
