# Benchmarks, built with -DGRASPKIT_BENCH=ON. Each area keeps its own folder
# (bench/<area>/: sources, scripts, RESULTS.md); bench/README.md collects the figures.
foreach(area core formats annotate augment calib depth motion infer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
