# Whole-command benchmark of `graspkit augment` (bench/augment/run.sh drives it).
graspkit_add_executable(augment_bench_data
  SRCS make_dataset.cc
  LINK_LIBS graspkit_formats graspkit_core opencv_imgcodecs opencv_imgproc fmt::fmt
)
graspkit_add_executable(augment_codec_floor
  SRCS codec_floor.cc
  LINK_LIBS graspkit_core opencv_imgcodecs TBB::tbb fmt::fmt
)
