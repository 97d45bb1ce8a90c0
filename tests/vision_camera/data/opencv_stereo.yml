%YAML:1.0
---
# cv::stereoCalibrate result; T in millimetres (the target's squares were given in mm).
image_width: 640
image_height: 480
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.4000000000000000e+02, 0., 3.2000000000000000e+02, 0.,
       6.4000000000000000e+02, 2.4000000000000000e+02, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.4000000000000000e+02, 0., 3.1600000000000000e+02, 0.,
       6.4000000000000000e+02, 2.4200000000000000e+02, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.9999387500625260e-01, 0., 3.4999928541710437e-03, 0., 1., 0.,
       -3.4999928541710437e-03, 0., 9.9999387500625260e-01 ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -6.0000000000000000e+01, 0., 0. ]
