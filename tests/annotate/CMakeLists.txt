graspkit_add_test(annotate
  SRCS
    detection_match_test.cc
    draw_test.cc
    fixture_images.cc
    grasp_rules_test.cc
    image_header_test.cc
    lint_fixture.cc
    lint_geometry_test.cc
    lint_test.cc
    render_test.cc
    split_plan_test.cc
    split_test.cc
  LINK_LIBS graspkit_annotate opencv_imgcodecs opencv_imgproc fmt::fmt
)

graspkit_add_test(annotate_cli
  SRCS
    cli_test.cc
    fixture_images.cc
    lint_fixture.cc
  LINK_LIBS opencv_imgcodecs fmt::fmt nlohmann_json::nlohmann_json
  LABELS cli
)

graspkit_add_test(annotate_interop
  SRCS
    interop_test.cc
  LINK_LIBS graspkit_annotate
  LABELS interop
)
