<?xml version="1.0"?>
<!-- The behaviors of the grasp mission (issue 8; thesis §3.2, §6.3.1, §7.3), wired once for
     every mission task: pre-position, the grasp approach of figure 3.6, the final close, lift
     and verify, the recovery motions (back off, reopen, retreat, safe stop) and the safety guard
     that runs with all of them. The primary perception of both images is the task's (so that a
     variant may binarize another way): its objects come in. A task's <sequencer> decides which behavior steps in which state
     (tasks/grasp_mission.xml); the others are silent, so their commands are absent.
     The arm's command is arbitrated explicitly:
       motion   (sequencing.arbiter, priority): pre-position, approach, final close, lift
       recovery (sequencing.arbiter, priority): motion's output, back off, retreat, safe stop
       guard    (mission.safety_guard): speed/acceleration limits, workspace, table and finger force guard,
                stop when the object leaves the view during the approach; the arm's input.
     The gripper's command: the first present of final close, reopen, retreat, safe stop. -->
<behavior name="grasp_mission" doc="The behaviors of a grasp mission, their arbitration and the safety guard.">
  <input name="left_object" to="pre.left_object approach.left_object" doc="The object selected in the left image"/>
  <input name="right_object" to="pre.right_object approach.right_object" doc="The object selected in the right image"/>
  <input name="tcp_pose" to="pre.tcp_pose close.tcp_pose lift.tcp_pose backoff.tcp_pose reopen.tcp_pose retreat.tcp_pose halt.tcp_pose guard.tcp_pose"
         doc="The tool pose [x y z qx qy qz qw] in the world (connect with delay=1: the arm's own output)"/>
  <input name="view_pose" to="close.view_pose" doc="The tool pose, delay=1 (the pose the last grasp points were seen from)"/>
  <input name="holding" to="close.holding lift.holding halt.holding" doc="Both fingers press the object (sim.finger_contacts)"/>
  <input name="gripper_status" to="lift.gripper_status halt.gripper_status" doc="The gripper's status (sim.gripper, connect with delay=1): the lift's and the safe stop's second opinion on whether an object is held"/>
  <input name="table_contact" to="close.table_contact guard.table_contact" doc="A finger touches the table"/>
  <input name="touched" to="lift.touched close.touched" doc="Name of the object held or touched"/>
  <input name="width_m" to="close.width_m" doc="The gripper's opening (sim.gripper's width_m)"/>
  <input name="left_force_n" to="close.left_force_n guard.left_force_n" doc="Normal force on the left (+X_e) finger (sim.finger_contacts)"/>
  <input name="right_force_n" to="close.right_force_n guard.right_force_n" doc="Normal force on the right (-X_e) finger (sim.finger_contacts)"/>
  <output name="velocity" from="guard.velocity" doc="The screw for the arm [vx vy vz wx wy wz] in the end-effector frame"/>
  <output name="gripper" from="gripper_command.out" doc="The gripper's command"/>
  <output name="gripper_width_m" from="close.gripper_width_m" doc="The opening for the 'width' command"/>
  <output name="points" from="approach.points" doc="The approach's 3D grasp points (left camera frame); connect to view the last estimate"/>
  <output name="max_error_px" from="approach.max_error_px" doc="The control law's largest grasp point error"/>
  <output name="error" from="approach.error" doc="Grasp points minus targets, px"/>
  <output name="law_status" from="approach.law_status" doc="The control law's status"/>
  <output name="tracking_status" from="approach.tracking_status" doc="The grasp tracker's status"/>
  <output name="grasp_evaluation" from="approach.grasp_evaluation" doc="The tracked grasp's type and evaluation, as text"/>
  <output name="left_grasp" from="approach.left_grasp" doc="The grasp tracked on the left image"/>
  <output name="right_grasp" from="approach.right_grasp" doc="The grasp on the right image"/>
  <output name="left_target" from="approach.left_target" doc="Target grasp points in the left image"/>
  <output name="right_target" from="approach.right_target" doc="Target grasp points in the right image"/>
  <output name="gate_status" from="approach.gate_status" doc="The stereo gate's status"/>
  <output name="guard_status" from="guard.status" doc="The safety guard's status"/>
  <output name="close_status" from="close.status" doc="The final close's phase"/>
  <output name="lift_status" from="lift.status" doc="Lift and verify's status"/>
  <output name="pre_status" from="pre.status" doc="Pre-position's status"/>
  <param name="translation" to="approach.translation" doc="moments, homography or bspline"/>
  <param name="dof" to="approach.dof" doc="4 or 6"/>
  <param name="landmark" to="approach.landmark" doc="Landmark file"/>
  <param name="approach_height_m" to="pre.approach_height_m" doc="tcp height above the table after pre-positioning"/>

  <!-- The object into view of both cameras, roughly centred (exact centring brings no benefit:
       the approach moves it anyway). -->
  <component id="pre" type="mission.pre_position">
    <param name="approach_height_m" value="0.28"/>
    <param name="tolerance_px" value="120"/>
  </component>
  <behavior id="approach" file="grasp_approach.xml"/>
  <component id="close" type="mission.final_close"/>
  <connect from="approach.points" to="close.points" delay="1"/>
  <component id="lift" type="mission.lift_verify"/>
  <component id="backoff" type="mission.retreat">  <!-- re_acquire, re_position: rise and look again -->
    <param name="rise_m" value="0.06"/>
    <param name="gripper" value="none"/>
    <param name="wait_s" value="0"/>
  </component>
  <component id="reopen" type="mission.retreat">   <!-- let the object go -->
    <param name="rise_m" value="0"/>
    <param name="wait_s" value="0.8"/>
  </component>
  <component id="retreat" type="mission.retreat">  <!-- rise with the fingers open before a retry -->
    <param name="rise_m" value="0.10"/>
  </component>
  <component id="halt" type="mission.retreat">     <!-- safe stop: zero velocity; the gripper opens, or keeps holding a held object -->
    <param name="rise_m" value="0"/>
    <param name="gripper_when_holding" value="hold"/>
  </component>

  <component id="motion" type="sequencing.arbiter">
    <param name="policy" value="priority"/>
    <param name="order" value="0 1 2 3"/>
  </component>
  <connect from="pre.velocity" to="motion.in0"/>
  <connect from="approach.velocity" to="motion.in1"/>
  <connect from="close.velocity" to="motion.in2"/>
  <connect from="lift.velocity" to="motion.in3"/>
  <component id="recovery" type="sequencing.arbiter">
    <param name="policy" value="priority"/>
    <param name="order" value="3 1 2 0"/>  <!-- the safe stop first: it suppresses every other motion -->
  </component>
  <connect from="motion.out" to="recovery.in0"/>
  <connect from="backoff.velocity" to="recovery.in1"/>
  <connect from="retreat.velocity" to="recovery.in2"/>
  <connect from="halt.velocity" to="recovery.in3"/>

  <component id="guard" type="mission.safety_guard"/>
  <connect from="recovery.out" to="guard.command"/>
  <connect from="approach.law_status" to="guard.approach_status"/>

  <component id="gripper_command" type="mission.select_command"/>
  <connect from="halt.gripper" to="gripper_command.in0"/>
  <connect from="close.gripper" to="gripper_command.in1"/>
  <connect from="reopen.gripper" to="gripper_command.in2"/>
  <connect from="retreat.gripper" to="gripper_command.in3"/>
</behavior>
