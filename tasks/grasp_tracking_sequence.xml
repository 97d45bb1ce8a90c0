<?xml version="1.0"?>
<!-- Grasp tracking on a stereo image sequence (thesis §5.4, algorithm 5.2, and the external grasp
     tracking of §5.3): primary perception of both cameras; on the left, a grasp is searched on
     the first object and then tracked (translated by the second-order moments, evaluated,
     recovered from the tracking window or searched again); the left grasp is translated to the
     right object and both grasp points are reconstructed in 3D. The annotated views are composed
     side by side and written as PNG frames and an AVI video.
     Make the sequence first:  agarre run tasks/make_stereo_sequence.xml
     then, from the same folder:  agarre run tasks/grasp_tracking_sequence.xml
     Results: out/tracking/tracking.avi and out/tracking/frames/frame_*.png -->
<task name="grasp_tracking_sequence" doc="Grasp tracking on the left images, translated to the right ones, written as an annotated video.">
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

  <component id="tracker" type="tracking.grasp_tracker">
    <param name="translation" value="moments"/>
    <param name="evaluation_tolerance" value="1"/>
    <param name="window_size" value="10"/>
  </component>
  <connect from="left_perception.object" to="tracker.object"/>

  <component id="stereo" type="tracking.stereo_translate">
    <param name="translation" value="moments"/>
    <param name="reference_side" value="left"/>
  </component>
  <connect from="tracker.grasp" to="stereo.grasp"/>
  <connect from="left_perception.object" to="stereo.reference_object"/>
  <connect from="right_perception.object" to="stereo.object"/>

  <component id="left_objects" type="vision.annotate_objects">
    <param name="caption" value="false"/>  <!-- the grasp layer writes its own -->
  </component>
  <component id="left_grasp" type="grasp.annotate"/>
  <connect from="camera.left" to="left_objects.image"/>
  <connect from="left_perception.object" to="left_objects.object"/>
  <connect from="left_objects.image" to="left_grasp.image"/>
  <connect from="tracker.grasp" to="left_grasp.grasp"/>
  <connect from="tracker.status" to="left_grasp.status"/>

  <component id="right_objects" type="vision.annotate_objects">
    <param name="caption" value="false"/>  <!-- the grasp layer writes its own -->
  </component>
  <component id="right_grasp" type="grasp.annotate"/>
  <connect from="camera.right" to="right_objects.image"/>
  <connect from="right_perception.object" to="right_objects.object"/>
  <connect from="right_objects.image" to="right_grasp.image"/>
  <connect from="stereo.grasp" to="right_grasp.grasp"/>
  <connect from="stereo.status" to="right_grasp.status"/>

  <component id="stereo_view" type="vision.side_by_side"/>
  <connect from="left_grasp.image" to="stereo_view.left"/>
  <connect from="right_grasp.image" to="stereo_view.right"/>
  <component id="recorder" type="vision.frame_writer">
    <param name="folder" value="out/tracking/frames"/>
    <param name="video" value="out/tracking/tracking.avi"/>
    <param name="fps" value="10"/>
    <param name="title" value="agarre: grasp tracking, left | right (translated)"/>
  </component>
  <connect from="stereo_view.image" to="recorder.image"/>
</task>
