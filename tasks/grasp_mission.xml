<?xml version="1.0"?>
<!-- The default grasp mission (issue 8; thesis §3.2 figures 3.5-3.6, §6.3.1, §7.3): the arm of
     sim/scenes/default.xml grasps the scene's object (the first one) from rendered stereo images
     and lifts it by 10 cm.
     pre-position -> grasp approach -> final close -> lift and verify -> succeeded, with the
     recoveries of sequencing.grasp_mission (re-acquire, re-position, reopen-retreat-retry, safe
     stop). The robot, the perception and the video are grasp_rig.xml's; this file adds the
     gripper, the behaviors of behaviors/grasp_mission.xml, the sequencer's states and events,
     and the time series.
     Run it with the option out (agarre run tasks/grasp_mission.xml, option out=out/mission), then
     agarre report out/mission: see docs/mission.md. (XML comments cannot hold two hyphens.)
     Leaves ${out}/series.csv (tcp, errors, velocity screw, object pose, grasp point targets,
     contacts, states), ${out}/mission.avi (the annotated stereo views) and, with the out option,
     the run report ${out}/report.json; ${out} is that folder, out/grasp_mission without it.
     The grasp is tracked with the B-spline translation (translation="bspline" below): with the
     moments the tracked grasp points wander along the object and the law settles less often
     (docs/mission.md: 27 of 44 objects against 42 in the campaign).
     Variants extend this file and change only what differs (<task extends="grasp_mission.xml">
     with <set> lines, docs/task-xml.md): grasp_mission_floating.xml (the floating gripper),
     grasp_mission_moments.xml, grasp_mission_homography_6dof.xml, grasp_mission_otsu.xml,
     grasp_mission_baseline_floating.xml. A change here reaches all of them. -->
<task extends="grasp_rig.xml" name="grasp_mission" doc="Grasps the scene's object with the simulated arm from rendered stereo images and lifts it.">
  <run cycles="3000"/>
  <component id="gripper" type="sim.gripper"/>
  <component id="contacts" type="sim.finger_contacts"/>

  <behavior id="mission" file="../behaviors/grasp_mission.xml">
    <param name="translation" value="bspline"/>
  </behavior>
  <connect from="left_perception.object" to="mission.left_object"/>
  <connect from="right_perception.object" to="mission.right_object"/>
  <connect from="arm.tcp_pose" to="mission.tcp_pose" delay="1"/>
  <connect from="arm.tcp_pose" to="mission.view_pose" delay="1"/>
  <connect from="contacts.holding" to="mission.holding"/>
  <connect from="gripper.status" to="mission.gripper_status" delay="1"/>
  <connect from="contacts.table_contact" to="mission.table_contact"/>
  <connect from="contacts.touched" to="mission.touched"/>
  <connect from="contacts.left_force_n" to="mission.left_force_n"/>
  <connect from="contacts.right_force_n" to="mission.right_force_n"/>
  <connect from="gripper.width_m" to="mission.width_m" delay="1"/>
  <connect from="mission.velocity" to="arm.velocity"/>
  <connect from="mission.gripper" to="gripper.command"/>
  <connect from="mission.gripper_width_m" to="gripper.width_m"/>

  <sequencer name="sequencer" type="sequencing.grasp_mission">
    <param name="max_retries" value="2"/>
    <state name="pre_position" behaviors="mission/pre left_perception right_perception" timeout_s="40"/>
    <state name="grasp_approach" behaviors="mission/approach left_perception right_perception" timeout_s="40"/>
    <!-- 40 s: the plan's descent and up to five more after a finger lands (about 2.5 s each) -->
    <state name="final_close" behaviors="mission/close" timeout_s="40"/>
    <state name="lift_verify" behaviors="mission/lift" timeout_s="15"/>
    <state name="re_acquire" behaviors="mission/backoff" timeout_s="10"/>
    <state name="re_position" behaviors="mission/backoff" timeout_s="10"/>
    <state name="reopen" behaviors="mission/reopen" timeout_s="5"/>
    <state name="retreat" behaviors="mission/retreat" timeout_s="10"/>
    <state name="safe_stop" behaviors="mission/halt"/>
    <event name="positioned" signal="mission/pre:positioned"/>
    <event name="converged" signal="mission/approach/law:converged"/>
    <event name="lost" signal="mission/approach/law:lost mission/guard:left_view"/>
    <event name="infeasible" signal="mission/approach/law:infeasible"/>
    <event name="grasped" signal="mission/close:grasped"/>
    <event name="contact_lost" signal="mission/close:missed"/>
    <event name="slipped" signal="mission/lift:slipped"/>
    <event name="verified" signal="mission/lift:verified"/>
    <event name="backed_off" signal="mission/backoff:finished"/>
    <event name="repositioned" signal="mission/backoff:finished"/>
    <event name="opened" signal="mission/reopen:finished"/>
    <event name="retreated" signal="mission/retreat:finished"/>
    <event name="stopped" signal="mission/halt:finished"/>
    <!-- any component's failed step (an exception, a step past its deadline) and the guard's workspace stop -->
    <event name="fault" signal="*:failed mission/guard:outside_workspace"/>
  </sequencer>

  <component id="series" type="mission.csv_log">
    <param name="file" value="${out}/series.csv"/>
    <param name="names" value="tcp error velocity object left_target right_target left_force right_force max_error_px width law phase grasp"/>
    <param name="sizes" value="7 8 6 7 4 4"/>
  </component>
  <connect from="arm.tcp_pose" to="series.v0"/>
  <connect from="mission.error" to="series.v1"/>
  <connect from="mission.velocity" to="series.v2"/>
  <connect from="truth.object_pose" to="series.v3"/>
  <connect from="mission.left_target" to="series.v4"/>
  <connect from="mission.right_target" to="series.v5"/>
  <connect from="contacts.left_force_n" to="series.s0"/>
  <connect from="contacts.right_force_n" to="series.s1"/>
  <connect from="mission.max_error_px" to="series.s2"/>
  <connect from="gripper.width_m" to="series.s3"/>
  <connect from="mission.law_status" to="series.t0"/>
  <connect from="mission.close_status" to="series.t1"/>
  <connect from="mission.grasp_evaluation" to="series.t2"/>
  <connect from="mission.left_grasp" to="left_view.grasp"/>
  <connect from="mission.tracking_status" to="left_view.status"/>
  <connect from="mission.right_grasp" to="right_view.grasp"/>
  <connect from="mission.law_status" to="right_view.status"/>
</task>
