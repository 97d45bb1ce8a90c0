%YAML:1.0
---
calibration_time: "Sat Dec 13 10:00:00 2025"
nr_of_frames: 25
image_width: 640
image_height: 480
board_width: 9
board_height: 6
square_size: 2.5000000000000001e-02
flags: 0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.5250000000000000e+02, 0., 3.1825000000000000e+02, 0.,
       6.5000000000000000e+02, 2.4175000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -2.1000000000000000e-01, 8.0000000000000002e-02,
       1.0000000000000000e-03, -5.0000000000000001e-04, 0. ]
avg_reprojection_error: 3.1e-01
