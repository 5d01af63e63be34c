# A 4-DOF arm with the fetch robot's structure: base yaw, then shoulder, elbow and wrist
# pitch joints in one vertical plane (docs/depth.md "Reachability"). The link lengths and
# limits are illustrative, not measured from the thesis arm.
name: fetch-4dof
shoulder_height_m: 0.10
links_m: [0.30, 0.30, 0.12]   # shoulder-elbow, elbow-wrist, wrist-tool centre point
elbow: up
approach_distance_m: 0.05
plane_tolerance_deg: 5
joints:
  - {name: base_yaw, min_deg: -150, max_deg: 150, offset_deg: 0}
  - {name: shoulder, min_deg: -10, max_deg: 170, offset_deg: 0}
  - {name: elbow, min_deg: -170, max_deg: 10, offset_deg: 0}
  - {name: wrist, min_deg: -150, max_deg: 150, offset_deg: 0}
