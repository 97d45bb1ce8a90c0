<?xml version="1.0"?>
<!-- Grasp search on still images (thesis §5.2, figures 5.7 and 5.10), offline: each image of
     a list goes through primary perception (light objects on black, as the MPEG-7 silhouettes)
     and the grasp search; the grasp regions, the candidate grasps and the selected one are
     drawn on it and written as a PNG. One image per cycle; the task ends after the last.
     From the source root:  agarre run tasks/grasp_still_images.xml
     Input: tasks/data/grasp_examples.txt, 256x256 MPEG-7 silhouettes from
     data/mpeg7-dev; set camera.left to another list file or to a folder of
     images of one size (vision.stereo_sequence refuses images of another size).
     Results: out/grasp/frame_*.png and out/grasp/times.txt -->
<task name="grasp_still_images" doc="Perception and grasp search on still images, written as annotated PNGs.">
  <clock mode="free" period="0.1"/>

  <component id="camera" type="vision.stereo_sequence">
    <param name="left" value="tasks/data/grasp_examples.txt"/>
    <param name="right" value=""/>
  </component>

  <behavior id="grasping" file="../behaviors/grasp_determination.xml">
    <param name="polarity" value="light_objects"/>
  </behavior>
  <connect from="camera.left" to="grasping.image"/>

  <component id="view" type="grasp.annotate"/>
  <connect from="camera.left" to="view.image"/>
  <connect from="grasping.candidates" to="view.candidates"/>
  <connect from="grasping.grasp" to="view.grasp"/>

  <component id="writer" type="vision.frame_writer">
    <param name="folder" value="out/grasp"/>
    <param name="window" value="off"/>
    <param name="title" value="agarre: grasp search on still images"/>
  </component>
  <connect from="view.image" to="writer.image"/>
</task>
