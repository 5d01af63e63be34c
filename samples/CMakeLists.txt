# Programs that regenerate the bundled samples (see samples/README.md).
graspkit_add_executable(render_tabletop
  SRCS tabletop/render_tabletop.cc
  LINK_LIBS graspkit_formats opencv_imgcodecs opencv_imgproc fmt::fmt
)
