// SPDX-License-Identifier: MIT
// Calibration boards: the spec users type, the board's corners in its own frame, and
// detection in an image.
//
// Spec strings (sizes in metres):
//   chessboard:COLSxROWS:SQUARE_M           inner corners across x down (OpenCV patternSize)
//   circles:COLSxROWS:SPACING_M[:asymmetric] circles per row x rows; asymmetric grids use
//                                           OpenCV's layout ((2j + i%2) * s, i * s)
//   charuco:SQUARESXxSQUARESY:SQUARE_M:MARKER_M:DICT_NAME   OpenCV CharucoBoard terms
//   modified-circles:COLSxROWS:SPACING_M    industrial_calibration's modified circle grid:
//                                           a symmetric grid with one larger dot at a corner
// Board frame: z = 0 on the board plane; chessboard and circle corners in OpenCV's
// calibration-sample order (row by row), ChArUco corners with OpenCV's corner ids. These
// follow OpenCV: z into the board (the camera on its -z side).
// The modified circle grid follows industrial_calibration instead: origin at the big dot,
// +x along its row (COLS dots), +y along its column (ROWS dots), z out of the printed face
// (toward the camera); dot id = row * COLS + col at (col, row) x spacing. The big dot
// fixes the corner and, seen from the front, x and y are counter-clockwise, so the grid's
// orientation is never ambiguous, even on a square grid.
// Pixel coordinates follow OpenCV (centre of the top-left pixel at (0, 0)).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/error.h"

namespace graspkit::calib {

enum class BoardKind { kChessboard, kCircles, kAsymmetricCircles, kCharuco, kModifiedCircles };

// The modified circle grid's big dot and other dots, diameter over spacing (as drawn by
// `calib simulate`; detection only needs the big dot to be the largest corner dot).
inline constexpr double kModifiedSmallDot = 0.5, kModifiedBigDot = 0.8;

// True for boards whose frame has z out of the printed face (the modified circle grid).
inline bool BoardFacesPlusZ(BoardKind kind) { return kind == BoardKind::kModifiedCircles; }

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
