// SPDX-License-Identifier: MIT
// Calibration boards: the spec users type, the board's corners in its own frame, and
// detection in an image.
//
// Spec strings (sizes in metres):
//   chessboard:COLSxROWS:SQUARE_M           inner corners across x down (OpenCV patternSize)
//   circles:COLSxROWS:SPACING_M[:asymmetric] circles per row x rows; asymmetric grids use
//                                           OpenCV's layout ((2j + i%2) * s, i * s)
//   charuco:SQUARESXxSQUARESY:SQUARE_M:MARKER_M:DICT_NAME   OpenCV CharucoBoard terms
// Board frame: z = 0 on the board plane; chessboard and circle corners in OpenCV's
// calibration-sample order (row by row), ChArUco corners with OpenCV's corner ids.
// Pixel coordinates follow OpenCV (centre of the top-left pixel at (0, 0)).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/error.h"

namespace graspkit::calib {

enum class BoardKind { kChessboard, kCircles, kAsymmetricCircles, kCharuco };

struct BoardSpec {
  BoardKind kind = BoardKind::kChessboard;
  int cols = 0;              // inner corners / circles per row; ChArUco squares across
  int rows = 0;              // inner corner rows / circle rows; ChArUco squares down
  double square_m = 0;       // square side, or circle spacing
  double marker_m = 0;       // ChArUco marker side
  std::string dictionary;    // ChArUco dictionary name, e.g. DICT_6X6_250
  std::string text;          // the spec as given
};

// Parses a spec string; the error quotes the spec and says which part is wrong.
Result<BoardSpec> ParseBoardSpec(const std::string& text);

// Every corner (circle centre) of the board in the board frame, indexed by corner id.
std::vector<Eigen::Vector3d> BoardPoints(const BoardSpec& spec);

// Corners found in one image: ids index BoardPoints(); pixels in OpenCV's pixel frame.
struct BoardObservation {
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> pixels;
  size_t size() const { return ids.size(); }
  bool empty() const { return ids.empty(); }
};

// The fewest corners a view needs to count as "board found" (and to give a pose).
int MinimumCorners(const BoardSpec& spec);

// Finds the board in an 8-bit grey or colour image. Empty when it is not found (a
// chessboard or circle grid must be seen whole; a ChArUco board needs MinimumCorners()
// corners that are not all on one line).
BoardObservation DetectBoard(const BoardSpec& spec, const cv::Mat& image);

}  // namespace graspkit::calib
