graspkit_add_test(infer
  SRCS
    coco_eval_test.cc
    eval_set_test.cc
  LINK_LIBS graspkit_infer
)
