# SPDX-License-Identifier: MIT
graspkit_add_test(calib
  SRCS
    board_test.cc
    camera_io_test.cc
    transform_test.cc
  LINK_LIBS graspkit_calib opencv_imgcodecs
)
graspkit_add_test(calib_interop
  SRCS
    intrinsics_interop_test.cc
  LINK_LIBS graspkit_calib opencv_imgcodecs
  LABELS interop
)
