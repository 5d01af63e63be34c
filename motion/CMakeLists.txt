# Moving objects: boxes over video frames (MOTChallenge text), the tracking metrics
# (CLEAR, Identity, HOTA as TrackEval), the trackers of graspkit track and the motion
# predictors of graspkit predict (physics baselines, and networks through OpenCV DNN).
# Needs core, formats, augment (mask sequences: their .npy shards and mask grasps) and
# infer (ONNX graphs re-declared before OpenCV imports them).
graspkit_add_library(motion
  SRCS
    assignment.cc
    box_kalman.cc
    mot_eval.cc
    mot_metrics.cc
    predict.cc
    predict_draw.cc
    predict_model.cc
    predict_run.cc
    predict_tracks.cc
    prediction_file.cc
    track_draw.cc
    track_io.cc
    track_run.cc
    tracker.cc
    track_table.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    graspkit_formats
    graspkit_augment
    graspkit_infer
    Eigen3::Eigen
    opencv_dnn
  PRIVATE_LINK_LIBS
    fmt::fmt
    TBB::tbb
    opencv_imgproc
    opencv_imgcodecs
)
