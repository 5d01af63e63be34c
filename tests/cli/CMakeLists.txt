graspkit_add_test(cli
  SRCS
    basics_test.cc
  LABELS cli
)
