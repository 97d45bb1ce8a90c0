<?xml version="1.0"?>
<!-- The simulated rig of the grasp tasks, written once (issue 8; thesis §3.2): the scene, the arm,
     the stereo head and the ground truth, the primary perception of both images, and the
     annotated stereo video ${out}/mission.avi. tasks/grasp_mission.xml and
     tasks/grasp_mission_approach.xml extend it with the behaviors that drive the arm, the
     gripper they need, their time series and what the views annotate. Alone it runs too: the
     arm stays still, and the video shows what both cameras see. -->
<task name="grasp_rig" doc="The simulated arm, stereo head and scene, the perception of both images and the stereo video.">
  <clock mode="lockstep" period="0.04" source="sim"/>
  <run cycles="100"/>

  <component id="sim" type="sim.world">
    <param name="scene" value="sim/scenes/default.xml"/>
  </component>
  <component id="head" type="sim.stereo_head"/>
  <component id="arm" type="sim.arm"/>
  <component id="truth" type="sim.ground_truth"/>

  <behavior id="left_perception" file="../behaviors/primary_perception.xml">
    <param name="criterion" value="closest"/>
    <param name="default_reference_px" value="369.5 322.8"/>
    <param name="polarity" value="light_objects"/>
    <param name="exclude_touching_border" value="true"/>
    <param name="min_object_area" value="400"/>
  </behavior>
  <behavior id="right_perception" file="../behaviors/primary_perception.xml">
    <param name="criterion" value="closest"/>
    <param name="default_reference_px" value="269.5 322.8"/>
    <param name="polarity" value="light_objects"/>
    <param name="exclude_touching_border" value="true"/>
    <param name="min_object_area" value="400"/>
  </behavior>
  <connect from="head.left" to="left_perception.image"/>
  <connect from="head.right" to="right_perception.image"/>
  <!-- Each image keeps to the object it selected: closest to its own last centroid, not the
       largest, which a distractor may be. At first, closest to where the table under the gripper
       appears (default_reference_px: the point 0.3 m below the end effector, 0.4 m in front of
       the cameras, projected through sim_stereo_head.xml: u0 +/- f 0.03/0.4, v0 + f 0.05/0.4),
       not the image centre: the cameras sit beside the approach axis. -->
  <connect from="left_perception.centroid" to="left_perception.reference" delay="1"/>
  <connect from="right_perception.centroid" to="right_perception.reference" delay="1"/>

  <component id="left_view" type="grasp.annotate"/>
  <component id="right_view" type="grasp.annotate"/>
  <connect from="head.left" to="left_view.image"/>
  <connect from="head.right" to="right_view.image"/>
  <component id="stereo_view" type="vision.side_by_side"/>
  <connect from="left_view.image" to="stereo_view.left"/>
  <connect from="right_view.image" to="stereo_view.right"/>
  <component id="video" type="vision.frame_writer">
    <param name="video" value="${out}/mission.avi"/>
    <param name="fps" value="25"/>
    <param name="window" value="off"/>
  </component>
  <connect from="stereo_view.image" to="video.image"/>
</task>
