// SPDX-License-Identifier: MIT
// Pictures of boards: the flat board itself, and what a camera sees of it (for
// `calib simulate` and for tests of the detectors). Pixels follow OpenCV.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/board.h"
#include "calib/camera.h"
#include "calib/transform.h"

namespace graspkit::calib {

// A flat 8-bit picture of the board (black on white, with a white margin) and the
// homography taking board coordinates (x_m, y_m, 1) to its pixels.
struct BoardTexture {
  cv::Mat image;
  Eigen::Matrix3d texture_from_board;
};

// `pixels_per_m` sets the resolution (rounded so that a square is a whole number of pixels).
BoardTexture DrawBoard(const BoardSpec& spec, double pixels_per_m);

// What `camera` sees of the board at `camera_from_board`: a grey background, the board
// warped into place with 2 x supersampling, then the camera's lens distortion applied.
cv::Mat RenderView(const BoardTexture& texture, const Camera& camera, const Rigid& camera_from_board,
                   int background = 128);

}  // namespace graspkit::calib
