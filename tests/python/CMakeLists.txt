# The Python module's tests (unittest, Debian's python3 and numpy), run against the build's
# package in build/python. Skipped when the module is not built.
if(NOT TARGET _graspkit)
  message(STATUS "graspkit: Python tests skipped (no Python module)")
  return()
endif()
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python/${name} COMMAND ${GRASPKIT_PYTHON_EXECUTABLE} -m unittest -v ${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python/${name} PROPERTIES LABELS unit
    ENVIRONMENT "PYTHONPATH=${GRASPKIT_PYTHON_DIR};GRASPKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
