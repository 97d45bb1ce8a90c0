<?xml version="1.0"?>
<!-- Writes a synthetic stereo image sequence for tasks/perception_stereo_sequence.xml: a plate
     with a hole, 8 cm across, 40 cm in front of the simulated stereo head, sliding 12 cm to the
     right and turning, under uneven light and camera noise. 60 frames at 10 Hz, PNG files with
     a times.txt index in out/stereo_sequence/left and .../right (relative to the current
     folder). Run from the source root:  agarre run tasks/make_stereo_sequence.xml -->
<task name="make_stereo_sequence" doc="Renders and writes a stereo sequence of a moving plate.">
  <clock mode="free" period="0.1"/>
  <run cycles="60"/>

  <component id="head" type="vision.synthetic_stereo">
    <param name="shape" value="rectangle_with_hole"/>
    <param name="size_m" value="0.08"/>
    <param name="depth_m" value="0.4"/>
    <param name="x_m" value="-0.06"/>
    <param name="y_m" value="0.01"/>
    <param name="vx_mps" value="0.02"/>
    <param name="omega_radps" value="0.3"/>
    <param name="object_grey" value="70"/>
    <param name="background_grey" value="190"/>
    <param name="light_gradient" value="40"/>
    <param name="noise_sigma" value="4"/>
  </component>
  <component id="left_files" type="vision.frame_writer">
    <param name="folder" value="out/stereo_sequence/left"/>
    <param name="window" value="off"/>
  </component>
  <component id="right_files" type="vision.frame_writer">
    <param name="folder" value="out/stereo_sequence/right"/>
    <param name="window" value="off"/>
  </component>
  <connect from="head.left" to="left_files.image"/>
  <connect from="head.right" to="right_files.image"/>
</task>
