graspkit_add_test(core
  SRCS
    files_test.cc
    image_codecs_test.cc
    angle_conventions_test.cc
    geometry_ops_test.cc
    random_test.cc
    report_test.cc
    rle_test.cc
    shard_test.cc
  LINK_LIBS graspkit_core
)

graspkit_add_test(core_interop
  SRCS
    coco_rle_interop_test.cc
  LINK_LIBS graspkit_core
  LABELS interop
)
