graspkit_add_test(annotate
  SRCS
    fixture_images.cc
    image_header_test.cc
    split_plan_test.cc
  LINK_LIBS graspkit_annotate opencv_imgcodecs
)
