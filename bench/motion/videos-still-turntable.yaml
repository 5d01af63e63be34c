# The numbering benchmark's objects that never leave the view (bench/motion/run.sh): six
# objects placed on the sample turntable and never picked off, 640 x 480 at 40 fps,
# detections reordered every frame, 5 % missed, 2 % false positives.
seed: 32
platform: turntable
frames: 1000
fps: 40
size: [640, 480]
px_per_cm: 8
initial_objects: [6, 6]
arrivals_per_s: 0
dwell_s: [1000000, 1000000]
max_objects: 6
object_scale: [0.45, 0.6]
min_gap_px: 8
images: false
turntable: {centre_px: null, radius_cm: [8, 24], speed_deg_s: [15, 45], direction: either}
detector:
  miss_p: 0.05
  false_positive_p: 0.02
  centre_jitter_px: 1.0
  size_jitter: 0.03
  reorder: true
  mask_noise: {p: 0.3, erode_dilate_px: [-2, 2], boundary_jitter_px: 1.0, holes: [0, 2], hole_radius_px: [1, 3]}
