# The benchmark pipeline of issue 7: flip (p 0.5), rotation +-10 deg (p 0.5), random crop
# (p 0.3), Gaussian blur (p 0.2), Gaussian noise (p 0.2), output JPEG quality 95.
seed: 1
copies: 1
jpeg_quality: 95
transforms:
  - {type: hflip, p: 0.5}
  - {type: rotate, p: 0.5, degrees: [-10, 10]}
  - {type: crop, p: 0.3, scale: [0.7, 0.9]}
  - {type: gaussian_blur, p: 0.2, sigma: [0.5, 1.5]}
  - {type: gaussian_noise, p: 0.2, std: [2, 8]}
