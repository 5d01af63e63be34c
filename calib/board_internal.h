// SPDX-License-Identifier: MIT
// calib-private: the OpenCV board object behind a ChArUco spec (detection and drawing).
#pragma once

#include <opencv2/aruco/charuco.hpp>

#include "calib/board.h"

namespace graspkit::calib {

cv::Ptr<cv::aruco::CharucoBoard> MakeCharucoBoard(const BoardSpec& spec);

}  // namespace graspkit::calib
