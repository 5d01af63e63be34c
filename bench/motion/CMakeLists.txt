# graspkit predict's parts apart from file reading and writing (RESULTS.md); run.sh adds
# the whole-command figures (track, predict, numbering and prediction accuracy).
graspkit_add_executable(predict_bench SRCS predict_bench.cc LINK_LIBS graspkit_motion TBB::tbb nlohmann_json::nlohmann_json opencv_imgproc)
