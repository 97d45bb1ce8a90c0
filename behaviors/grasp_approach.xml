<?xml version="1.0"?>
<!-- The grasp approach of thesis figure 3.6 (§3.2, ch. 4-6), after the primary perception of
     both images (behaviors/primary_perception.xml, in the task, so that a task may binarize
     another way and share it with pre-positioning): grasp search and tracking on the left one (algorithm 5.2); the left grasp translated to the
     right object (external grasp tracking, §5.3); the target generator (§6.4) against the
     landmark segment; the visual-servoing control law (§6.5). Its `velocity` is the end
     effector's screw in its own frame, for the arm (through the mission's arbiter). It ends,
     for a sequencer, with the law's signals: converged (the grasp points at their targets,
     which stop short of the grasp, §6.3.2), lost, infeasible, diverging.
     Variants: translation (moments, homography, bspline), dof (4, 6). -->
<behavior name="grasp_approach" doc="Grasp search and tracking, stereo translation, target generator and control law of thesis figure 3.6.">
  <input name="left_object" to="tracker.object stereo.reference_object generator.left_object" doc="The object selected in the left image (primary perception)"/>
  <input name="right_object" to="stereo.object generator.right_object" doc="The same object in the right image"/>
  <output name="velocity" from="law.velocity" doc="End-effector screw [vx vy vz wx wy wz] in its own frame; absent without a target"/>
  <output name="max_error_px" from="law.max_error_px" doc="Largest grasp point to target distance in either image"/>
  <output name="error" from="law.error" doc="Grasp points minus targets, px, left then right"/>
  <output name="law_status" from="law.status" doc="The control law's status"/>
  <output name="left_grasp" from="tracker.grasp" doc="The grasp tracked on the left image"/>
  <output name="right_grasp" from="stereo.grasp" doc="The same grasp on the right image"/>
  <output name="points" from="stereo.points" doc="3D grasp points [X1 Y1 Z1 X2 Y2 Z2] in the left camera frame (m)"/>
  <output name="tracking_status" from="tracker.status" doc="The grasp tracker's status"/>
  <output name="grasp_evaluation" from="tracker.evaluation" doc="The tracked grasp's type and evaluation, as text"/>
  <output name="gate_status" from="gate.status" doc="The stereo gate's status"/>
  <output name="target_status" from="generator.status" doc="The target generator's status"/>
  <output name="left_target" from="generator.left_points" doc="Target grasp points in the left image [u1 v1 u2 v2]"/>
  <output name="right_target" from="generator.right_points" doc="Target grasp points in the right image"/>
  <param name="translation" to="tracker.translation stereo.translation" default="moments" doc="moments, homography or bspline (grasp tracking and stereo translation)"/>
  <param name="max_opening_m" to="tracker.max_opening_m" default="0.09" doc="Largest grasp searched on the object (m), projected at its depth; below the landmark segment's 105 mm, so that a long object is grasped across, not along; 0: no limit"/>
  <param name="finger_pads" to="tracker.finger_pads" default="true" doc="Keep only grasps whose 20 mm finger pads, coming down 7 mm outside each contact, meet the object at the contacts alone (docs/grasp-search.md, Finger pads); false: the thesis's contact points alone"/>
  <param name="disparity_max_shift_px" to="stereo.disparity_max_shift_px" default="15" doc="Right grasp points checked against the left ones carried by the centroids' disparity (0: off)"/>
  <param name="lost_after_s" to="law.lost_after_s" default="3" doc="The law raises lost after this long without a target (0: never)"/>
  <param name="landmark" to="generator.landmark" default="plugins/control/data/sim_grasp_landmark.xml" doc="Landmark file (scripts/make_sim_landmark.sh)"/>
  <param name="calibration" to="stereo.calibration generator.calibration law.calibration" doc="Stereo head file; empty: the simulated head"/>
  <param name="smoothing" to="tracker.smoothing" doc="Filter on the tracked grasp points: none, exponential, moving_average, kalman"/>
  <param name="dof" to="law.dof" default="4" doc="4 or 6 controlled degrees of freedom"/>
  <param name="gain" to="law.gain" default="1.0" doc="λ of the control law"/>
  <param name="converged_error_px" to="law.converged_error_px" default="2.5" doc="Convergence threshold"/>
  <param name="settled_error_px" to="law.settled_error_px" default="8" doc="Also converged below this when the error stops decreasing (rough calibration)"/>
  <param name="max_linear_speed_m_s" to="law.max_linear_speed_m_s" default="0.08" doc="Speed limit of the law"/>
  <param name="max_angular_speed_rad_s" to="law.max_angular_speed_rad_s" default="0.6" doc="Turn rate limit of the law"/>
  <param name="max_linear_acceleration_m_s2" to="law.max_linear_acceleration_m_s2" default="0.3" doc="Acceleration limit of the law"/>
  <param name="max_angular_acceleration_rad_s2" to="law.max_angular_acceleration_rad_s2" default="3" doc="Angular acceleration limit of the law"/>

  <component id="tracker" type="tracking.grasp_tracker">
    <param name="evaluation_tolerance" value="1"/>
    <param name="smoothing" value="exponential"/>  <!-- the rendered contours jitter by a pixel or two -->
    <param name="window_size" value="10"/>
    <param name="hold_circular_grasps" value="true"/>  <!-- along u: the fingers' line of the landmark -->
    <!-- max_opening_m is projected at the object's depth: the stereo points' once reconstructed,
         before that the camera's height after pre-positioning (0.28 m + 0.1 m). -->
    <param name="depth_m" value="0.37"/>
    <param name="facing_point_contacts" value="true"/>  <!-- triangles: a side against the opposite corner -->
  </component>

  <component id="stereo" type="tracking.stereo_translate">
    <param name="reference_side" value="left"/>
  </component>
  <connect from="tracker.grasp" to="stereo.grasp"/>
  <connect from="stereo.depth_m" to="tracker.depth_m" delay="1"/>

  <!-- The generator computes its target once: give it the right grasp once the stereo
       correspondence is consistent (same rows in both images) and steady: a nearly square object
       may be matched a quarter turn off while the grasp is still searched again each cycle. -->
  <component id="gate" type="mission.stereo_gate"/>
  <connect from="stereo.grasp" to="gate.right_grasp"/>
  <connect from="stereo.points" to="gate.points"/>
  <connect from="tracker.grasp" to="gate.left_grasp"/>

  <component id="generator" type="control.target_generator">
    <param name="max_turn_deg" value="135"/>  <!-- no half turns of the grasp (docs/control.md, departure 18) -->
    <!-- Objects near the view's size: a box corner a few pixels out is not the object (docs/control.md, departure 19). -->
    <param name="observability_margin_px" value="12"/>
  </component>
  <connect from="tracker.grasp" to="generator.left_grasp"/>
  <connect from="gate.right_grasp" to="generator.right_grasp"/>
  <connect from="tracker.status" to="generator.tracking_status"/>

  <component id="law" type="control.visual_servo">
    <param name="converged_cycles" value="5"/>
  </component>
  <connect from="tracker.grasp" to="law.left_grasp"/>
  <connect from="stereo.grasp" to="law.right_grasp"/>
  <connect from="generator.target" to="law.target"/>
</behavior>
