graspkit_add_test(formats
  SRCS
    fixtures.cc
    bad_input_test.cc
    derive_test.cc
    io_test.cc
    labelme_test.cc
    rolabelimg_test.cc
    roundtrip_test.cc
    voc_test.cc
  LINK_LIBS graspkit_formats opencv_imgcodecs
)
