# Synthesis: composite scenes and mask sequences (augment/composite*, sequence*, ...).
graspkit_add_test(augment_synth
  SRCS
    composite_config_test.cc
    composite_run_test.cc
    composite_test.cc
    cutout_test.cc
    sequence_config_test.cc
    sequence_run_test.cc
    sequence_test.cc
  LINK_LIBS graspkit_augment
)
