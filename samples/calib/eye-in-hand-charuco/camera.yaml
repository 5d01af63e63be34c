%YAML:1.0
---
image_width: 1280
image_height: 1024
camera_model: pinhole
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1000., 0., 6.3950000000000000e+02, 0., 1000.,
       5.1150000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
