# `graspkit report`: one self-contained HTML page per dataset, evaluation, calibration or
# augmentation, laid out from the figures the other libraries compute.
graspkit_add_library(report
  SRCS
    calib_page.cc
    charts.cc
    dataset_page.cc
    eval_page.cc
    figure_tiles.cc
    html_page.cc
    page_options.cc
    synth_page.cc
    thumbnails.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    graspkit_formats
    graspkit_annotate
    graspkit_infer
  PRIVATE_LINK_LIBS
    TBB::tbb
    fmt::fmt
    opencv_imgproc
)
