add_library(graspkit_augment_test_scene STATIC scene.cc)
target_link_libraries(graspkit_augment_test_scene PUBLIC graspkit_core opencv_imgproc)
target_include_directories(graspkit_augment_test_scene PUBLIC ${PROJECT_SOURCE_DIR})

graspkit_add_test(augment
  SRCS
    clip_test.cc
    config_test.cc
    photometric_test.cc
    pipeline_test.cc
    jpeg_codec_test.cc
    stream_test.cc
    warp_object_test.cc
    warp_pixels_test.cc
  LINK_LIBS graspkit_augment graspkit_augment_test_scene opencv_imgcodecs
)

graspkit_add_test(augment_cli
  SRCS
    augment_cli_test.cc
  LINK_LIBS graspkit_formats graspkit_augment_test_scene fmt::fmt opencv_imgcodecs
  LABELS cli
)

graspkit_add_test(augment_interop
  SRCS
    augment_interop_test.cc
  LINK_LIBS graspkit_augment graspkit_augment_test_scene
  LABELS interop
)

# Synthesis: composite scenes and mask sequences (augment/composite*, sequence*, ...).
graspkit_add_test(augment_synth
  SRCS
    composite_config_test.cc
    composite_run_test.cc
    composite_test.cc
    cutout_test.cc
    sequence_config_test.cc
    sequence_run_test.cc
    sequence_test.cc
    synth_docs_test.cc
    video_test.cc
  LINK_LIBS graspkit_augment opencv_imgcodecs
)

graspkit_add_test(augment_synth_cli
  SRCS
    synth_cli_test.cc
  LINK_LIBS graspkit_augment
  LABELS cli
)

graspkit_add_test(augment_synth_interop
  SRCS
    synth_interop_test.cc
  LINK_LIBS graspkit_augment graspkit_formats
  LABELS interop
)
