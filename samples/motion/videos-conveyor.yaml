# Objects riding the sorting cell's conveyor past a 640 x 480 camera at 40 fps, entering
# upstream and leaving downstream, with a detector that misses 5 % and invents 2 %
# (docs/motion.md lists every key):
#   graspkit videos --objects samples/tabletop/labelme --config samples/motion/videos-conveyor.yaml \
#     --count 2 --out /tmp/videos
seed: 5
platform: conveyor
frames: 400
fps: 40
size: [640, 480]
px_per_cm: 8
initial_objects: [3, 5]
arrivals_per_s: 1.5
max_objects: 20
object_scale: [0.45, 0.7]
min_gap_px: 8
conveyor: {direction_deg: 0, direction_jitter_deg: 4, speed_cm_s: [6, 12]}
detector:
  miss_p: 0.05
  false_positive_p: 0.02
  centre_jitter_px: 1.0
  size_jitter: 0.03
  reorder: true
  mask_noise: {p: 0.3, erode_dilate_px: [-2, 2], boundary_jitter_px: 1.0, holes: [0, 2], hole_radius_px: [1, 3]}
