# The depth library's hot paths (grasp estimation per object, whole-image normals) and,
# when PCL is installed, PCL's normals on the same neighbourhoods as the baseline; see
# RESULTS.md. run.sh adds the whole-command figures (scenes per second, accuracy).
graspkit_add_executable(grasp_bench SRCS grasp_bench.cc LINK_LIBS graspkit_depth TBB::tbb fmt::fmt)
find_path(GRASPKIT_BENCH_PCL_INCLUDE pcl/features/normal_3d.h PATH_SUFFIXES pcl-1.13 pcl-1.12)
find_library(GRASPKIT_BENCH_PCL_COMMON pcl_common)
if(GRASPKIT_BENCH_PCL_INCLUDE AND GRASPKIT_BENCH_PCL_COMMON)
  target_include_directories(grasp_bench SYSTEM PRIVATE ${GRASPKIT_BENCH_PCL_INCLUDE})
  target_link_libraries(grasp_bench PRIVATE ${GRASPKIT_BENCH_PCL_COMMON})
  target_compile_definitions(grasp_bench PRIVATE GRASPKIT_BENCH_PCL)
endif()
