graspkit_add_executable(bench_core
  SRCS geometry_bench.cc
  LINK_LIBS graspkit_core benchmark::benchmark opencv_imgproc
)
