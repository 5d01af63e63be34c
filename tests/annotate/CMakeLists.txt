graspkit_add_test(annotate
  SRCS
    detection_match_test.cc
    fixture_images.cc
    grasp_rules_test.cc
    image_header_test.cc
    lint_fixture.cc
    lint_geometry_test.cc
    lint_test.cc
    render_test.cc
    split_plan_test.cc
  LINK_LIBS graspkit_annotate opencv_imgcodecs opencv_imgproc fmt::fmt
)
