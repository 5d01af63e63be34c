# SPDX-License-Identifier: MIT
# Hand-eye accuracy against every OpenCV closed form (bench/calib/RESULTS.md).
graspkit_add_executable(bench_calib_hand_eye
  SRCS hand_eye_accuracy.cc hand_eye_bound.cc
  LINK_LIBS graspkit_calib TBB::tbb fmt::fmt
)
