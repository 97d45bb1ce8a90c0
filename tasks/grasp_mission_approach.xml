<?xml version="1.0"?>
<!-- The grasp approach alone (thesis figure 3.6) in the simulator, to measure its convergence:
     the scene's object, the perception of both images and behaviors/grasp_approach.xml driving
     sim.arm (through the safety guard) for <run cycles>; no sequencer, so the run goes on after
     convergence (the law holds the target). The time
     series go to out/approach/series.csv, the annotated stereo video to out/approach/.
       agarre run tasks/grasp_mission_approach.xml                  (the arm, sim/scenes/default.xml)
       agarre run tasks/grasp_mission_approach.xml - -set sim.scene=sim/scenes/floating.xml
     (two dashes: "- -" is written split here because XML comments may not hold two.) -->
<task name="grasp_mission_approach" doc="The visual grasp approach of figure 3.6 in the simulator, for a fixed number of cycles.">
  <clock mode="lockstep" period="0.04" source="sim"/>
  <run cycles="300"/>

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
  <behavior id="approach" file="../behaviors/grasp_approach.xml">
    <param name="translation" value="bspline"/>
  </behavior>
  <connect from="left_perception.object" to="approach.left_object"/>
  <connect from="right_perception.object" to="approach.right_object"/>

  <component id="guard" type="mission.safety_guard"/>
  <connect from="approach.velocity" to="guard.command"/>
  <connect from="arm.tcp_pose" to="guard.tcp_pose" delay="1"/>
  <connect from="approach.law_status" to="guard.approach_status"/>
  <connect from="guard.velocity" to="arm.velocity"/>


  <component id="series" type="mission.csv_log">
    <param name="file" value="out/approach/series.csv"/>
    <param name="names" value="tcp error velocity object max_error_px law tracking"/>
    <param name="sizes" value="7 8 6 7"/>
  </component>
  <connect from="arm.tcp_pose" to="series.v0"/>
  <connect from="approach.error" to="series.v1"/>
  <connect from="guard.velocity" to="series.v2"/>
  <connect from="truth.object_pose" to="series.v3"/>
  <connect from="approach.max_error_px" to="series.s0"/>
  <connect from="approach.law_status" to="series.t0"/>
  <connect from="approach.tracking_status" to="series.t1"/>

  <component id="left_view" type="grasp.annotate"/>
  <component id="right_view" type="grasp.annotate"/>
  <connect from="head.left" to="left_view.image"/>
  <connect from="approach.left_grasp" to="left_view.grasp"/>
  <connect from="approach.tracking_status" to="left_view.status"/>
  <connect from="head.right" to="right_view.image"/>
  <connect from="approach.right_grasp" to="right_view.grasp"/>
  <connect from="approach.law_status" to="right_view.status"/>
  <component id="stereo_view" type="vision.side_by_side"/>
  <connect from="left_view.image" to="stereo_view.left"/>
  <connect from="right_view.image" to="stereo_view.right"/>
  <component id="video" type="vision.frame_writer">
    <param name="video" value="out/approach/approach.avi"/>
    <param name="fps" value="25"/>
    <param name="window" value="off"/>
  </component>
  <connect from="stereo_view.image" to="video.image"/>
</task>
