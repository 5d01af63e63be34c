graspkit_add_test(core
  SRCS
    files_test.cc
    angle_conventions_test.cc
    geometry_ops_test.cc
    random_test.cc
    report_test.cc
    rle_test.cc
  LINK_LIBS graspkit_core
)
