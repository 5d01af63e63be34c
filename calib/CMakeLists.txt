# SPDX-License-Identifier: MIT
# Calibration: intrinsics, hand-eye / eye-to-hand, point registration, pose files,
# simulation. Needs only core; Ceres and yaml-cpp stay inside.
graspkit_add_library(calib
  SRCS
    board.cc
    board_render.cc
    camera.cc
    camera_io.cc
    corners_io.cc
    hand_eye.cc
    hand_eye_closed_form.cc
    hand_eye_command.cc
    hand_eye_refine.cc
    intrinsics.cc
    json_parse.cc
    intrinsics_run.cc
    motion_check.cc
    opencv_storage.cc
    output.cc
    pnp.cc
    points.cc
    points_io.cc
    pose_io.cc
    reprojection.cc
    simulate.cc
    solver_util.cc
    transform.cc
    transform_io.cc
    views.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    opencv_calib3d
    opencv_aruco
    Eigen3::Eigen
  PRIVATE_LINK_LIBS
    Ceres::ceres
    yaml-cpp
    PkgConfig::TINYXML2
    fmt::fmt
    TBB::tbb
)
# Linked into the Python extension (a shared object) as well as into the programs.
set_target_properties(graspkit_calib PROPERTIES POSITION_INDEPENDENT_CODE ON)
