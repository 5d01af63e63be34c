# The composite benchmark's scenes (bench/augment/synth_run.sh): 640x480, 2-4 objects,
# hard edges, JPEG quality 95; overlap allowed, occluded labels reduced to what shows.
seed: 1
size: [640, 480]
objects: [2, 4]
scale: [0.7, 1.1]
rotation_deg: [-180, 180]
hflip_p: 0.5
min_visible_fraction: 0.2
edge: hard
jpeg_quality: 95
