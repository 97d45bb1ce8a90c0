image_width: 640
image_height: 480
camera_name: narrow_stereo/left
camera_matrix:
  rows: 3
  cols: 3
  data: [ 645.5,    0.  ,  322.25,
            0.  ,  644.  ,  238.75,
            0.  ,    0.  ,    1.   ]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.05, 0.012, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [ 0.99995, 0.0,  -0.01,
          0.0,     1.0,   0.0,
          0.01,    0.0,   0.99995]
projection_matrix:
  rows: 3
  cols: 4
  data: [ 640.0,   0.0, 320.0, 0.0,
            0.0, 640.0, 240.0, 0.0,
            0.0,   0.0,   1.0, 0.0]
