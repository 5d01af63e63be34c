graspkit_add_test(infer
  SRCS
    coco_eval_test.cc
    dota_poly_iou_test.cc
    eval_partial_test.cc
    eval_plots_test.cc
    eval_set_test.cc
    fscore_test.cc
    grasp_eval_test.cc
    infer_reference_test.cc
    latency_eval_test.cc
    letterbox_nms_test.cc
    numpy_argsort_test.cc
    onnx_graph_test.cc
    prediction_eval_test.cc
    shape_iou_models_test.cc
    voc_eval_test.cc
  LINK_LIBS graspkit_infer opencv_imgcodecs fmt::fmt
)

graspkit_add_test(infer_cli
  SRCS
    eval_cli_test.cc
    infer_cli_test.cc
  LINK_LIBS opencv_imgcodecs
  LABELS cli
)

graspkit_add_test(infer_interop
  SRCS
    coco_interop_test.cc
  LINK_LIBS graspkit_infer graspkit_formats
  LABELS interop
)
