graspkit_add_test(formats
  SRCS
    bad_input_test.cc
    coco_results_test.cc
    coco_test.cc
    derive_test.cc
    dota_task1_test.cc
    dota_test.cc
    fixtures.cc
    generated_datasets.cc
    grasp_lists_test.cc
    io_test.cc
    json_parse_test.cc
    json_stream_test.cc
    labelme_test.cc
    rolabelimg_test.cc
    roundtrip_test.cc
    samples_test.cc
    stream_io_test.cc
    text_numbers_test.cc
    voc_detections_test.cc
    voc_segmentation_test.cc
    voc_test.cc
    webdataset_test.cc
    xml_scan_test.cc
    xml_trees.cc
    yolo_test.cc
  LINK_LIBS graspkit_formats opencv_imgcodecs PkgConfig::TINYXML2
)

graspkit_add_test(formats_cli
  SRCS
    cli_bad_input_test.cc
    cli_test.cc
    fixtures.cc
    webdataset_cli_test.cc
  LINK_LIBS graspkit_formats opencv_imgcodecs
  LABELS cli
)

graspkit_add_test(formats_interop
  SRCS
    coco_interop_test.cc
    dota_interop_test.cc
    fixtures.cc
    generated_datasets.cc
    interop_test.cc
    xml_scan_interop_test.cc
    xml_trees.cc
  LINK_LIBS graspkit_formats opencv_imgcodecs PkgConfig::TINYXML2
  LABELS interop
)
