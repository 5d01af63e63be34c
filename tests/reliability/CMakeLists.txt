# Fault injection, hostile input and determinism across commands (docs/reliability.md): each
# runs the real binary.
find_package(ZLIB REQUIRED)  # the image bomb test writes its PNG
graspkit_add_test(reliability
  SRCS
    commands.cc
    determinism_test.cc
    faults_test.cc
    hostile_input_test.cc
  LINK_LIBS graspkit_formats ZLIB::ZLIB
  LABELS cli
)
