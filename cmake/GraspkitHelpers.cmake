# Helpers that keep each folder's CMakeLists to a few lines (after COLMAP's
# COLMAP_ADD_LIBRARY). The PUBLIC_LINK_LIBS list of a library is its dependency
# contract: a reader can draw the graph from these calls alone.

add_library(graspkit_warnings INTERFACE)
target_compile_options(graspkit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-sign-compare)

# graspkit_add_library(NAME SRCS a.cc b.cc PUBLIC_LINK_LIBS ... PRIVATE_LINK_LIBS ...)
# Defines target graspkit_NAME; includes resolve from the repository root.
function(graspkit_add_library name)
  cmake_parse_arguments(ARG "" "" "SRCS;PUBLIC_LINK_LIBS;PRIVATE_LINK_LIBS" ${ARGN})
  add_library(graspkit_${name} STATIC ${ARG_SRCS})
  target_include_directories(graspkit_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(graspkit_${name}
    PUBLIC ${ARG_PUBLIC_LINK_LIBS}
    PRIVATE graspkit_warnings ${ARG_PRIVATE_LINK_LIBS})
endfunction()

# graspkit_add_executable(NAME SRCS ... LINK_LIBS ...)
function(graspkit_add_executable name)
  cmake_parse_arguments(ARG "" "" "SRCS;LINK_LIBS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  target_link_libraries(${name} PRIVATE graspkit_warnings ${ARG_LINK_LIBS})
endfunction()

# graspkit_add_test(NAME SRCS ... LINK_LIBS ... LABELS unit|cli|interop)
# One executable per folder of tests; each gtest case becomes its own CTest entry
# named <folder>/<Suite>.<Case>, labelled for `ctest -L`.
function(graspkit_add_test name)
  cmake_parse_arguments(ARG "" "" "SRCS;LINK_LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(test_${name} ${ARG_SRCS})
  target_link_libraries(test_${name} PRIVATE graspkit_warnings graspkit_test_kit ${ARG_LINK_LIBS})
  gtest_discover_tests(test_${name}
    TEST_PREFIX "${name}/"
    PROPERTIES LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()
