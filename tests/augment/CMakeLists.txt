# Synthesis: composite scenes and mask sequences (augment/composite*, sequence*, ...).
graspkit_add_test(augment_synth
  SRCS
    composite_test.cc
    composite_config_test.cc
    cutout_test.cc
  LINK_LIBS graspkit_augment
)
