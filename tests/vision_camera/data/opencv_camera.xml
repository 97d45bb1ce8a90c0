<?xml version="1.0"?>
<opencv_storage>
<calibration_time>"Sat Dec 13 10:05:00 2025"</calibration_time>
<image_width>1280</image_width>
<image_height>960</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    1.1000000000000000e+03 0. 6.3950000000000000e+02 0.
    1.1000000000000000e+03 4.7950000000000000e+02 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    0. 0. 0. 0. 0.</data></distortion_coefficients>
</opencv_storage>
