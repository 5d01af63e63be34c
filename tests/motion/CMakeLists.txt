# SPDX-License-Identifier: MIT
graspkit_add_test(motion
  SRCS
    assignment_test.cc
    mot_metrics_test.cc
    predict_model_test.cc
    predict_test.cc
    track_table_test.cc
    tracker_test.cc
  LINK_LIBS graspkit_motion nlohmann_json::nlohmann_json fmt::fmt
)
graspkit_add_test(motion_cli
  SRCS
    cli_test.cc
  LINK_LIBS graspkit_motion nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli
)
