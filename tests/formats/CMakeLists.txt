graspkit_add_test(formats
  SRCS
    coco_results_test.cc
    coco_test.cc
    dota_task1_test.cc
    dota_test.cc
    json_stream_test.cc
    generated_datasets.cc
  LINK_LIBS graspkit_formats
)

graspkit_add_test(formats_interop
  SRCS
    coco_interop_test.cc
    dota_interop_test.cc
    generated_datasets.cc
  LINK_LIBS graspkit_formats
  LABELS interop
)
