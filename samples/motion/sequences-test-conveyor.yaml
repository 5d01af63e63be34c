# Held-out conveyor sequences for graspkit predict's benchmark (bench/motion): belt speeds
# between the two ranges the sample networks were trained on (tools/models/train_predictors.py
# trains on 3-4.5 and 6-8 cm/s), objects from the val split of samples/tabletop (never
# seen in training), the paper's timing (3 frames and 5 future steps 20 frames apart at
# 40 fps) and mask noise like its masks (eroded or dilated edges, torn boundaries, holes).
seed: 101
platform: conveyor
px_per_cm: 3.2
size: [128, 128]
frames: 3
horizon: 5
interval: 20
fps: 40
object_scale: [0.15, 0.22]
conveyor: {direction_deg: 0, direction_jitter_deg: 0, speed_cm_s: [4.5, 6]}
noise: {p: 0.3, erode_dilate_px: [-1, 1], boundary_jitter_px: 0.8, holes: [0, 2], hole_radius_px: [1, 2]}
