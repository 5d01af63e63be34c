# SPDX-License-Identifier: MIT
graspkit_add_test(depth
  SRCS
    arm_test.cc
    camera_rays_test.cc
    depth_image_test.cc
    grasp_estimate_test.cc
    grasp_rule_test.cc
    normals_test.cc
    pick_order_test.cc
    scene_test.cc
  LINK_LIBS graspkit_depth opencv_imgcodecs fmt::fmt
)
graspkit_add_test(depth_cli
  SRCS
    cli_test.cc
  LINK_LIBS graspkit_depth opencv_imgcodecs nlohmann_json::nlohmann_json
  LABELS cli
)
# The normals cross-checked against PCL's NormalEstimation (libpcl-dev: scripts/install-deps
# --tests). A test-only dependency: graspkit itself never links PCL.
find_path(GRASPKIT_PCL_INCLUDE pcl/features/normal_3d.h PATH_SUFFIXES pcl-1.13 pcl-1.12)
find_library(GRASPKIT_PCL_COMMON pcl_common)
if(GRASPKIT_PCL_INCLUDE AND GRASPKIT_PCL_COMMON)
  graspkit_add_test(depth_pcl
    SRCS pcl_normals_test.cc
    LINK_LIBS graspkit_depth ${GRASPKIT_PCL_COMMON}
    LABELS interop
  )
  target_include_directories(test_depth_pcl SYSTEM PRIVATE ${GRASPKIT_PCL_INCLUDE})
else()
  message(STATUS "PCL not found: the PCL normals cross-check is not built (scripts/install-deps --tests installs it)")
endif()
