# The evaluator: matching, AP/F-score/grasp/prediction/latency metrics, reports, plots.
graspkit_add_library(infer
  SRCS
    box_iou_model.cc
    coco_eval.cc
    dota_poly_iou.cc
    eval_set.cc
    fscore.cc
    grasp_eval.cc
    iou_model.cc
    overlap.cc
    voc_eval.cc
  PUBLIC_LINK_LIBS
    graspkit_core
  PRIVATE_LINK_LIBS
    fmt::fmt
    TBB::tbb
)
