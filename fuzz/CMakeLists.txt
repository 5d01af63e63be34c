# Fuzz targets, one per reader of outside input (docs/reliability.md). Each calls the entry
# point the commands call. With GRASPKIT_FUZZ (clang, scripts/fuzz) each is a libFuzzer
# program; otherwise each is linked with replay_main.cc, and the test suite replays the
# committed inputs under tests/fuzz/<target>/ through it (regressions and seeds).
function(graspkit_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LINK_LIBS" ${ARGN})
  if(GRASPKIT_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cc)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} ${name}_fuzz.cc replay_main.cc)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE graspkit_warnings ${ARG_LINK_LIBS})
  if(NOT GRASPKIT_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/${name})
    add_test(NAME fuzz/${name}.replay COMMAND fuzz_${name} ${PROJECT_SOURCE_DIR}/tests/fuzz/${name})
    set_tests_properties(fuzz/${name}.replay PROPERTIES LABELS unit)
  endif()
endfunction()

graspkit_add_fuzz_target(voc_xml LINK_LIBS graspkit_formats)
graspkit_add_fuzz_target(labelme LINK_LIBS graspkit_formats)
graspkit_add_fuzz_target(coco LINK_LIBS graspkit_formats)
graspkit_add_fuzz_target(text_labels LINK_LIBS graspkit_formats)
graspkit_add_fuzz_target(image_header LINK_LIBS graspkit_formats)
graspkit_add_fuzz_target(file_readers LINK_LIBS graspkit_formats)
graspkit_add_fuzz_target(calib_files LINK_LIBS graspkit_calib)
graspkit_add_fuzz_target(augment_yaml LINK_LIBS graspkit_augment)
graspkit_add_fuzz_target(depth_yaml LINK_LIBS graspkit_depth)
graspkit_add_fuzz_target(mot_text LINK_LIBS graspkit_motion)
