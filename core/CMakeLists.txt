graspkit_add_library(core
  SRCS
    angle_conventions.cc
    dataset.cc
    error.cc
    files.cc
    geometry.cc
    geometry_ops.cc
    image_codecs.cc
    memory.cc
    progress.cc
    random.cc
    report.cc
    rle.cc
    shard.cc
  PUBLIC_LINK_LIBS
    tl::expected
    nlohmann_json::nlohmann_json
    opencv_core
    opencv_imgproc
  PRIVATE_LINK_LIBS
    fmt::fmt
    TBB::tbb
    ${CMAKE_DL_LIBS}
)
# image_codecs.cc opens OpenCV's imgcodecs on first use instead of linking it (see there).
target_compile_definitions(graspkit_core PRIVATE
  GRASPKIT_IMGCODECS_SONAME="$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>")
# Linked into the Python extension (a shared object) as well as into the programs.
set_target_properties(graspkit_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
