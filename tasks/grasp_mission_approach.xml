<?xml version="1.0"?>
<!-- The grasp approach alone (thesis figure 3.6) in the simulator, to measure its convergence:
     the rig of grasp_rig.xml (the scene's object, the perception of both images) and
     behaviors/grasp_approach.xml driving sim.arm (through the safety guard) for <run cycles>; no
     sequencer, so the run goes on after convergence (the law holds the target). The time
     series go to out/approach/series.csv, the annotated stereo video to out/approach/.
       agarre run tasks/grasp_mission_approach.xml                  (the arm, sim/scenes/default.xml)
       agarre run tasks/grasp_mission_approach.xml - -set sim.scene=sim/scenes/floating.xml
     (two dashes: "- -" is written split here because XML comments may not hold two.) -->
<task extends="grasp_rig.xml" name="grasp_mission_approach" doc="The visual grasp approach of figure 3.6 in the simulator, for a fixed number of cycles.">
  <run cycles="300"/>
  <set param="video.video" value="out/approach/approach.avi"/>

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

  <connect from="approach.left_grasp" to="left_view.grasp"/>
  <connect from="approach.tracking_status" to="left_view.status"/>
  <connect from="approach.right_grasp" to="right_view.grasp"/>
  <connect from="approach.law_status" to="right_view.status"/>
</task>
