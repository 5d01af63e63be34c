# Moving objects: boxes over video frames (MOTChallenge text), the tracking metrics
# (CLEAR, Identity, HOTA as TrackEval), the trackers of graspkit track and the motion
# predictors of graspkit predict. Needs core and formats.
graspkit_add_library(motion
  SRCS
    assignment.cc
    box_kalman.cc
    mot_eval.cc
    mot_metrics.cc
    track_io.cc
    track_run.cc
    tracker.cc
    track_table.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    graspkit_formats
    Eigen3::Eigen
  PRIVATE_LINK_LIBS
    fmt::fmt
)
