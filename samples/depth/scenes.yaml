# graspkit scenes: a sorting cell's top-down RGB-D camera over a table of simple solids,
# some stacked (docs/depth.md lists every key). Lengths in metres, angles in degrees.
seed: 7
camera:
  width: 640
  height: 480
  fx: 615.0          # a RealSense D435's colour-registered depth at 640 x 480
  fy: 615.0
  cx: 319.5          # OpenCV convention: the centre of the top-left pixel at (0, 0)
  cy: 239.5
  position_m: [0.45, 0.0, 0.75]   # camera centre in the robot base frame
  target_m: [0.45, 0.0, 0.0]      # straight down
  image_up: [1, 0, 0]             # the far side of the table is up in the image
table:
  z_m: 0.0
  area_centre_m: [0.45, 0.0]
  area_size_m: [0.36, 0.26]
  colour: [150, 140, 125]
objects: [3, 6]
stack_p: 0.7
min_visible_px: 30
noise: clean          # or sensor: see noise.* in docs/depth.md
depth_encoding: png16-mm
colour_format: png
labels: coco
