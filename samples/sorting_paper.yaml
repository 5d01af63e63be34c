# The sorting-cell paper's augmentation: horizontal flips, rotation, cropping, blurring
# and Gaussian noise, each with its own probability, stacked at random.
# Every key is described in docs/augment.md.
seed: 1
copies: 4
keep_original: true
min_visibility: 0.3
transforms:
  - {type: hflip, p: 0.5}
  - {type: rotate, p: 0.5, degrees: [-15, 15]}
  - {type: crop, p: 0.3, scale: [0.7, 0.9], min_visibility: 0.5}
  - {type: gaussian_blur, p: 0.2, sigma: [0.5, 1.5]}
  - {type: gaussian_noise, p: 0.2, std: [2, 8]}
