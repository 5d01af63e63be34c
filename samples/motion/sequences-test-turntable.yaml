# Held-out turntable sequences for graspkit predict's benchmark (bench/motion): angular
# speeds and radii between the ranges the sample networks were trained on
# (tools/models/train_predictors.py trains on 15-25 and 35-45 deg/s, radii 4-8 and
# 11-14 cm), objects from the val split of samples/tabletop, the paper's timing and mask
# noise like its masks.
seed: 102
platform: turntable
px_per_cm: 3.2
size: [128, 128]
frames: 3
horizon: 5
interval: 20
fps: 40
object_scale: [0.15, 0.22]
turntable: {centre_px: null, radius_cm: [8, 11], speed_deg_s: [25, 35], direction: either}
noise: {p: 0.3, erode_dilate_px: [-1, 1], boundary_jitter_px: 0.8, holes: [0, 2], hole_radius_px: [1, 2]}
