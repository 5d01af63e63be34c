# The one binary links every library that exists; each command file uses its own.
set(graspkit_cli_libs graspkit_core)
foreach(lib formats annotate augment calib depth motion infer report)
  if(TARGET graspkit_${lib})
    list(APPEND graspkit_cli_libs graspkit_${lib})
  endif()
endforeach()

graspkit_add_executable(graspkit
  SRCS
    main.cc
    cli_util.cc
    annotate_commands.cc
    augment_commands.cc
    calib_commands.cc
    depth_commands.cc
    formats_commands.cc
    read_flags.cc
    eval_flags.cc
    infer_commands.cc
    merge_commands.cc
    report_commands.cc
    motion_commands.cc
    synth_commands.cc
  LINK_LIBS
    ${graspkit_cli_libs}
    CLI11::CLI11
    fmt::fmt
)
target_compile_definitions(graspkit PRIVATE GRASPKIT_VERSION="${PROJECT_VERSION}")
