# The tracking speed benchmark's input (bench/motion/run.sh): 20 objects always on a
# turntable under a 1280 x 960 camera, labels only (no images), the detector of the
# numbering benchmark (5 % misses, 2 % false positives, jitter, reordered).
seed: 31
platform: turntable
frames: 10000
fps: 40
size: [1280, 960]
px_per_cm: 8
initial_objects: [20, 20]
arrivals_per_s: 0
dwell_s: [1000000, 1000000]
max_objects: 20
object_scale: [0.2, 0.26]
min_gap_px: 4
images: false
turntable: {centre_px: null, radius_cm: [5, 58], speed_deg_s: [15, 45], direction: either}
detector: {miss_p: 0.05, false_positive_p: 0.02, centre_jitter_px: 1.0, size_jitter: 0.03, reorder: true}
