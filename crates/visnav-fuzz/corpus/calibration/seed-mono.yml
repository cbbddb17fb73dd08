%YAML 1.2
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 612.34567890123446, 0., 319.87654321000002, 0.,
       611.98765432109872, 240.12345678899999, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.26637260909660682, -0.038588898922304653,
       0.0017831947042852964, -0.00028122100441115472,
       0.23839153080878486 ]
