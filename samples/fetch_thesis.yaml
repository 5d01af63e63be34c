# The fetch-robot thesis: small rotations of 1 to 5 degrees either way. Its boxes were
# recomputed from their rotated corners (box_rule: corners); objects with polygons or
# masks get exact boxes instead.
seed: 1
copies: 4
keep_original: true
box_rule: corners
transforms:
  - {type: rotate, degrees: [1, 5], random_sign: true}
