# graspkit scenes: the fetch robot's Kinect, looking obliquely down at a table in front of
# the robot, with the sensor's noise (Kinect-like levels; docs/depth.md "Depth noise").
seed: 11
camera:
  width: 640
  height: 480
  fx: 525.0
  fy: 525.0
  cx: 319.5
  cy: 239.5
  position_m: [0.05, 0.0, 0.60]
  target_m: [0.45, 0.0, 0.0]
  image_up: [0, 0, 1]
table:
  z_m: 0.0
  area_centre_m: [0.42, 0.0]
  area_size_m: [0.26, 0.30]
objects: [3, 5]
stack_p: 0.35
noise:
  model: sensor
  sigma_base_m: 0.0012      # Nguyen et al. 2012: sigma(z) = 1.2 mm + 1.9 mm/m^2 (z - 0.4 m)^2
  sigma_quad: 0.0019
  sigma_ref_m: 0.4
  baseline_m: 0.075         # the projector 7.5 cm to the camera's right: shadows
  disparity_step_px: 0.125  # Kinect v1's 1/8-pixel disparity
  edge_threshold_m: 0.02
  edge_missing_p: 0.5
  flying_p: 0.25
  dropout_p: 0.002
