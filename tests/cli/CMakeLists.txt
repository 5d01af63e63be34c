graspkit_add_test(cli
  SRCS
    basics_test.cc
    merge_cli_test.cc
  LABELS cli
)

# The demo's tour (scripts/tour, what scripts/demo runs after building): every step on the
# bundled samples, so that the README's first command cannot silently break.
add_test(NAME cli/DemoTourRunsEveryStep
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/tour ${CMAKE_CURRENT_BINARY_DIR}/tour-out $<TARGET_FILE:graspkit>)
set_tests_properties(cli/DemoTourRunsEveryStep PROPERTIES LABELS cli TIMEOUT 300)
