# Depth and grasp geometry: rendered RGB-D scenes with exact truth (graspkit scenes),
# grasp points, normals, pick order and reachability from registered depth (graspkit
# grasp), and their evaluation (eval --metric grasp3d). Needs core, formats and calib.
graspkit_add_library(depth
  SRCS
    arm.cc
    camera_rays.cc
    depth_image.cc
    depth_noise.cc
    grasp3d_eval.cc
    grasp_draw.cc
    grasp_estimate.cc
    grasp_rule.cc
    grasp_run.cc
    json_geometry.cc
    normals.cc
    object_region.cc
    pick_order.cc
    scene.cc
    scene_config.cc
    scene_render.cc
    scenes_run.cc
    solids.cc
    table_plane.cc
    yaml_fields.cc
  PUBLIC_LINK_LIBS
    graspkit_core
    graspkit_formats
    graspkit_calib
    Eigen3::Eigen
  PRIVATE_LINK_LIBS
    yaml-cpp
    fmt::fmt
    TBB::tbb
    opencv_imgproc
)
