<?xml version="1.0"?>
<!-- Renders the landmark template of landmark_scene.xml with the simulated stereo head, for the
     off-line landmark procedure (thesis §6.4.5, algorithm 6.1). Run by
     scripts/make_sim_landmark.sh, which sets the scene and the output folders. -->
<task name="landmark_template" doc="The template card seen by the simulated stereo head at the approach height, written as PNG files.">
  <clock mode="lockstep" period="0.04" source="sim"/>
  <run cycles="3"/>

  <component id="sim" type="sim.world">
    <param name="scene" value="plugins/mission/data/landmark_scene.xml"/>
  </component>
  <component id="head" type="sim.stereo_head"/>
  <component id="left_writer" type="vision.frame_writer">
    <param name="folder" value="out/landmark/left"/>
    <param name="window" value="off"/>
  </component>
  <component id="right_writer" type="vision.frame_writer">
    <param name="folder" value="out/landmark/right"/>
    <param name="window" value="off"/>
  </component>
  <connect from="head.left" to="left_writer.image"/>
  <connect from="head.right" to="right_writer.image"/>
</task>
