# Objects turning on the sample turntable under a 640 x 480 camera at 40 fps, placed and
# picked off as they go (docs/motion.md lists every key):
#   graspkit videos --objects samples/tabletop/labelme --config samples/motion/videos-turntable.yaml \
#     --count 2 --out /tmp/videos
seed: 6
platform: turntable
frames: 400
fps: 40
size: [640, 480]
px_per_cm: 8
initial_objects: [4, 6]
arrivals_per_s: 0.4
dwell_s: [6, 20]
max_objects: 8
object_scale: [0.45, 0.6]
min_gap_px: 8
turntable: {centre_px: null, radius_cm: [8, 24], speed_deg_s: [15, 45], direction: either}
detector:
  miss_p: 0.05
  false_positive_p: 0.02
  centre_jitter_px: 1.0
  size_jitter: 0.03
  reorder: true
  mask_noise: {p: 0.3, erode_dilate_px: [-2, 2], boundary_jitter_px: 1.0, holes: [0, 2], hole_radius_px: [1, 3]}
