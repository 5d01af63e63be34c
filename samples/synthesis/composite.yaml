# Composite scenes of 2-4 objects on the sample platforms (docs/synthesis.md lists every key):
#   graspkit composite --objects samples/tabletop/labelme --backgrounds samples/synthesis/backgrounds \
#     --count 100 --out /tmp/scenes --to coco --config samples/synthesis/composite.yaml
seed: 7
size: [640, 480]
objects: [2, 4]
scale: [0.7, 1.1]
rotation_deg: [-180, 180]
hflip_p: 0.5
overlap: max
max_overlap: 0.4
min_visible_fraction: 0.25
occluded: drop
edge: blur
blur_sigma_px: 1.2
photometric: {p: 0.5, brightness: [-0.08, 0.08], contrast: [0.85, 1.15], hue_deg: [-6, 6], saturation: [0.85, 1.15]}
regions:
  conveyor.jpg: [[[0, 140], [640, 140], [640, 380], [0, 380]]]
  turntable.jpg: [[[520, 240], [505, 317], [461, 381], [397, 425], [320, 440], [243, 425], [179, 381], [135, 317],
                   [120, 240], [135, 163], [179, 99], [243, 55], [320, 40], [397, 55], [461, 99], [505, 163]]]
