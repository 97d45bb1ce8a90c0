image_width: 640
image_height: 480
camera_name: narrow_stereo/right
camera_matrix:
  rows: 3
  cols: 3
  data: [ 643.5,    0.  ,  317.75,
            0.  ,  642.  ,  241.25,
            0.  ,    0.  ,    1.   ]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.048, 0.011, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [ 0.99995, 0.0,  0.01,
          0.0,     1.0,  0.0,
         -0.01,    0.0,  0.99995]
projection_matrix:
  rows: 3
  cols: 4
  data: [ 640.0,   0.0, 320.0, -38.4,
            0.0, 640.0, 240.0,   0.0,
            0.0,   0.0,   1.0,   0.0]
