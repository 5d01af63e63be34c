# The inference engine (ONNX graphs repaired and cut, OpenCV DNN, decoders, NMS, masks) and
# the evaluator: matching, AP/F-score/grasp/prediction/latency metrics, reports, plots.
graspkit_add_library(infer
  SRCS
    box_iou_model.cc
    coco_eval.cc
    csv_table.cc
    detection_writer.cc
    dota_poly_iou.cc
    eval_model.cc
    eval_partial.cc
    eval_plots.cc
    eval_report.cc
    eval_set.cc
    evaluate.cc
    fscore.cc
    grasp_eval.cc
    iou_model.cc
    latency_eval.cc
    letterbox.cc
    mask_assembly.cc
    model.cc
    nms.cc
    oks_iou_model.cc
    numpy_argsort.cc
    onnx_graph.cc
    overlap.cc
    plot_canvas.cc
    prediction_eval.cc
    run_inference.cc
    shape_iou_models.cc
    voc_eval.cc
    yolact.cc
    yolo_decode.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    graspkit_formats
    opencv_dnn
  PRIVATE_LINK_LIBS
    onnx_proto
    protobuf::libprotobuf
    fmt::fmt
    TBB::tbb
    opencv_imgproc
)
# Linked into the Python extension (a shared object) as well as into the programs.
set_target_properties(graspkit_infer PROPERTIES POSITION_INDEPENDENT_CODE ON)
