# SPDX-License-Identifier: MIT
graspkit_add_test(calib
  SRCS
    board_test.cc
    camera_io_test.cc
    hand_eye_held_out_test.cc
    hand_eye_test.cc
    intrinsics_test.cc
    points_test.cc
    pose_io_test.cc
    simulate_test.cc
    transform_test.cc
  LINK_LIBS graspkit_calib opencv_imgcodecs fmt::fmt
)
graspkit_add_test(calib_interop
  SRCS
    hand_eye_interop_test.cc
    intrinsics_interop_test.cc
  LINK_LIBS graspkit_calib opencv_imgcodecs nlohmann_json::nlohmann_json
  LABELS interop
)
graspkit_add_test(calib_cli
  SRCS
    cli_test.cc
  LINK_LIBS opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json Eigen3::Eigen
  LABELS cli
)
