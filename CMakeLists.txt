# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(graspkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRASPKIT_TESTS "Build the test suites" ON)
option(GRASPKIT_BENCH "Build the benchmarks" OFF)
option(GRASPKIT_PYTHON "Build the Python module (import graspkit; needs pybind11-dev, python3-dev)" ON)
# scripts/fuzz: clang with -fsanitize=fuzzer-no-link,address,undefined; only the libraries
# the fuzz targets need (fuzz/), no programs, tests or module.
option(GRASPKIT_FUZZ "Build the fuzz targets as libFuzzer programs" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/GraspkitHelpers.cmake)
include(cmake/GraspkitDependencies.cmake)

# One library per folder, listed in dependency order (DESIGN.md: core -> formats -> the
# four application libraries -> cli). A folder joins the build once it has a CMakeLists.
set(graspkit_folders core formats annotate augment calib depth motion infer report cli)
if(GRASPKIT_FUZZ)
  set(graspkit_folders core formats augment calib depth infer motion)
endif()
foreach(folder ${graspkit_folders})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
if(GRASPKIT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# Sample generators (samples/README.md); they use the libraries like any program.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/samples/CMakeLists.txt)
  add_subdirectory(samples)
endif()

# `import graspkit` (python/; docs/python.md).
if(GRASPKIT_PYTHON)
  add_subdirectory(python)
endif()

if(GRASPKIT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets as corpus replayers (fuzz/CMakeLists.txt), replayed by the tests.
if(GRASPKIT_TESTS)
  add_subdirectory(fuzz)
endif()
if(GRASPKIT_BENCH)
  add_subdirectory(bench)
endif()
