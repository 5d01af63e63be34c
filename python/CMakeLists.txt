# `import graspkit` (docs/python.md): the _graspkit extension built from the libraries the
# command line uses, beside the pure-Python package around it, in build/python/graspkit,
# so that PYTHONPATH=build/python imports the build. Debian's python3 (not whichever
# python3 is first on PATH) and pybind11-dev.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "graspkit: no Python module (needs pybind11-dev and python3-dev: scripts/install-deps)")
  return()
endif()
set(GRASPKIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(GRASPKIT_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
pybind11_add_module(_graspkit NO_EXTRAS module.cc objects.cc mask_bindings.cc coco_bindings.cc dataset_bindings.cc
  augment_bindings.cc calib_bindings.cc infer_bindings.cc)  # NO_EXTRAS: no LTO (the libraries are not built with it)
target_include_directories(_graspkit PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_graspkit PRIVATE graspkit_core graspkit_formats graspkit_augment graspkit_calib graspkit_infer TBB::tbb
  graspkit_warnings)
set_target_properties(_graspkit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/graspkit)
# The package's Python files and type hints (.pyi, py.typed), copied at build time so that
# edits reach the build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graspkit/*.py ${CMAKE_CURRENT_SOURCE_DIR}/graspkit/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/graspkit/py.typed)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/graspkit/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${file} ${CMAKE_BINARY_DIR}/python/graspkit/${name}
    DEPENDS ${file})
  list(APPEND copied ${CMAKE_BINARY_DIR}/python/graspkit/${name})
endforeach()
add_custom_target(graspkit_python_package ALL DEPENDS ${copied})
add_dependencies(_graspkit graspkit_python_package)
