include(GoogleTest)

add_library(graspkit_test_kit STATIC kit/test_kit.cc)
target_include_directories(graspkit_test_kit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspkit_test_kit PUBLIC GTest::gtest GTest::gtest_main GTest::gmock)
target_compile_definitions(graspkit_test_kit PRIVATE
  GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPKIT_BINARY="$<TARGET_FILE:graspkit>")
add_dependencies(graspkit_test_kit graspkit)

# tests/<folder>/ mirrors each library folder; a folder joins once it has a CMakeLists.
foreach(folder core formats annotate augment calib depth motion infer report cli reliability python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
