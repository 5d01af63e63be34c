# SPDX-License-Identifier: MIT
# Calibration: intrinsics, hand-eye / eye-to-hand, point registration, pose files,
# simulation. Needs only core; Ceres and yaml-cpp stay inside.
graspkit_add_library(calib
  SRCS
    board.cc
    board_render.cc
    camera.cc
    camera_io.cc
    intrinsics.cc
    intrinsics_run.cc
    output.cc
    reprojection.cc
    solver_util.cc
    transform.cc
    views.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    opencv_calib3d
    opencv_aruco
    Eigen3::Eigen
  PRIVATE_LINK_LIBS
    Ceres::ceres
    yaml-cpp
    fmt::fmt
    opencv_imgcodecs
    TBB::tbb
)
