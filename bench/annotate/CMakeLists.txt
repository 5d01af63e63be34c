# lint against its floor (image headers + annotation reads); see RESULTS.md.
graspkit_add_executable(lint_bench SRCS lint_bench.cc LINK_LIBS graspkit_annotate TBB::tbb opencv_imgcodecs opencv_imgproc fmt::fmt)
