# Masks of objects on the sample turntable, as the moving-object paper's prediction network
# takes them (docs/synthesis.md lists every key):
#   graspkit sequences --objects samples/tabletop/labelme --count 1000 --out /tmp/seq \
#     --config samples/synthesis/sequences.yaml
seed: 3
platform: turntable
px_per_cm: 3.2
size: [128, 128]
frames: 3
horizon: 5
interval: 20
fps: 40
object_scale: [0.15, 0.22]
turntable: {centre_px: null, radius_cm: [4, 14], speed_deg_s: [15, 45], direction: either}
conveyor: {direction_deg: 0, direction_jitter_deg: 5, speed_cm_s: [3, 6]}
noise: {p: 0.3, erode_dilate_px: [-1, 1], boundary_jitter_px: 0.8, holes: [0, 2], hole_radius_px: [1, 2]}
