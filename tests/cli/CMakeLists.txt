graspkit_add_test(cli
  SRCS
    basics_test.cc
    merge_cli_test.cc
    scale_examples_test.cc
    shards_test.cc
  LINK_LIBS yaml-cpp
  LABELS cli
)
# The cluster examples run the binary by name, as a job script does.
target_compile_definitions(test_cli PRIVATE GRASPKIT_BINARY="$<TARGET_FILE:graspkit>")

# The demo's tour (scripts/tour, what scripts/demo runs after building): every step on the
# bundled samples, so that the README's first command cannot silently break.
add_test(NAME cli/DemoTourRunsEveryStep
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/tour ${CMAKE_CURRENT_BINARY_DIR}/tour-out $<TARGET_FILE:graspkit>)
set_tests_properties(cli/DemoTourRunsEveryStep PROPERTIES LABELS cli TIMEOUT 300)
