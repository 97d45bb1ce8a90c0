<?xml version="1.0"?>
<!-- Primary perception (thesis ch. 4) on a stereo image sequence, with active sensing (§7.3)
     and the global viewer (§6.6): each camera's images go through binarization, object
     extraction and selection; the window around the object found is fed back, one cycle
     late, so later images are processed only there; the annotated left and right views are
     composed side by side and written as PNG frames and an AVI video.
     Make the sequence first:  agarre run tasks/make_stereo_sequence.xml
     then, from the same folder:  agarre run tasks/perception_stereo_sequence.xml
     Results: out/perception/stereo.avi and out/perception/frames/frame_*.png -->
<task name="perception_stereo_sequence" doc="Perception of both cameras on a stereo sequence, written as an annotated video.">
  <clock mode="free" period="0.1"/>
  <executor threads="2"/>

  <component id="camera" type="vision.stereo_sequence">
    <param name="left" value="out/stereo_sequence/left"/>
    <param name="right" value="out/stereo_sequence/right"/>
  </component>

  <behavior id="left_perception" file="../behaviors/primary_perception.xml">
    <param name="polarity" value="dark_objects"/>
  </behavior>
  <behavior id="right_perception" file="../behaviors/primary_perception.xml">
    <param name="polarity" value="dark_objects"/>
  </behavior>
  <connect from="camera.left" to="left_perception.image"/>
  <connect from="camera.right" to="right_perception.image"/>
  <!-- active sensing: next cycle, look only around the object found in this one -->
  <connect from="left_perception.roi" to="camera.roi_left" delay="1"/>
  <connect from="right_perception.roi" to="camera.roi_right" delay="1"/>

  <component id="left_view" type="vision.annotate_objects"/>
  <component id="right_view" type="vision.annotate_objects"/>
  <connect from="camera.left" to="left_view.image"/>
  <connect from="left_perception.objects" to="left_view.objects"/>
  <connect from="left_perception.object" to="left_view.object"/>
  <connect from="camera.right" to="right_view.image"/>
  <connect from="right_perception.objects" to="right_view.objects"/>
  <connect from="right_perception.object" to="right_view.object"/>

  <component id="stereo_view" type="vision.side_by_side"/>
  <connect from="left_view.image" to="stereo_view.left"/>
  <connect from="right_view.image" to="stereo_view.right"/>
  <component id="recorder" type="vision.frame_writer">
    <param name="folder" value="out/perception/frames"/>
    <param name="video" value="out/perception/stereo.avi"/>
    <param name="fps" value="10"/>
    <param name="title" value="agarre: primary perception, left | right"/>
  </component>
  <connect from="stereo_view.image" to="recorder.image"/>
</task>
