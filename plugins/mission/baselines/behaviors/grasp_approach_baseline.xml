<?xml version="1.0"?>
<!-- The grasp approach of behaviors/grasp_approach.xml with a baseline grasp instead of the
     thesis's grasp search and tracking (issue 8, the grasp campaign): baseline.grasp (naive or
     antipodal, param method) takes the tracker's place and ports, so the stereo translation and
     the control law are the default approach's. A behavior of its own, not a <set> on
     grasp_approach.xml: the tracker's parameters, its depth input and the generator's settings
     differ. tasks/grasp_mission_baseline_floating.xml puts it in the mission's place of the
     approach with <set behavior="mission/approach" file="...">; it exports what
     behaviors/grasp_mission.xml reads of an approach. -->
<behavior name="grasp_approach_baseline" doc="The grasp approach of figure 3.6 with a baseline grasp (baseline.grasp) instead of the grasp search and tracking.">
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
  <output name="grasp_evaluation" from="tracker.status" doc="The baseline's status and reason, in the place of the tracker's evaluation text"/>
  <output name="gate_status" from="gate.status" doc="The stereo gate's status"/>
  <output name="target_status" from="generator.status" doc="The target generator's status"/>
  <output name="left_target" from="generator.left_points" doc="Target grasp points in the left image [u1 v1 u2 v2]"/>
  <output name="right_target" from="generator.right_points" doc="Target grasp points in the right image"/>
  <param name="translation" to="stereo.translation" default="moments" doc="moments, homography or bspline (stereo translation)"/>
  <param name="method" to="tracker.method" default="naive" doc="The baseline: naive or antipodal"/>
  <param name="disparity_max_shift_px" to="stereo.disparity_max_shift_px" default="15" doc="Right grasp points checked against the left ones carried by the centroids' disparity (0: off)"/>
  <param name="lost_after_s" to="law.lost_after_s" default="3" doc="The law raises lost after this long without a target (0: never)"/>
  <param name="landmark" to="generator.landmark" default="plugins/control/data/sim_grasp_landmark.xml" doc="Landmark file (scripts/make_sim_landmark.sh)"/>
  <param name="calibration" to="stereo.calibration generator.calibration law.calibration" doc="Stereo head file; empty: the simulated head"/>
  <param name="smoothing_weight" to="tracker.smoothing_weight" doc="Exponential smoothing of the baseline's points (1: none)"/>
  <param name="dof" to="law.dof" default="4" doc="4 or 6 controlled degrees of freedom"/>
  <param name="gain" to="law.gain" default="1.0" doc="λ of the control law"/>
  <param name="converged_error_px" to="law.converged_error_px" default="2.5" doc="Convergence threshold"/>
  <param name="settled_error_px" to="law.settled_error_px" default="8" doc="Also converged below this when the error stops decreasing (rough calibration)"/>
  <param name="max_linear_speed_m_s" to="law.max_linear_speed_m_s" default="0.08" doc="Speed limit of the law"/>
  <param name="max_angular_speed_rad_s" to="law.max_angular_speed_rad_s" default="0.6" doc="Turn rate limit of the law"/>
  <param name="max_linear_acceleration_m_s2" to="law.max_linear_acceleration_m_s2" default="0.3" doc="Acceleration limit of the law"/>
  <param name="max_angular_acceleration_rad_s2" to="law.max_angular_acceleration_rad_s2" default="3" doc="Angular acceleration limit of the law"/>

  <!-- The baseline in the tracker's place (same id, ports and status words). -->
  <component id="tracker" type="baseline.grasp">
    <!-- The fingers open 97 mm (the landmark segment): about 165 px where the approach starts,
         the object's top some 0.38 m before the cameras; the limit then grows with the object. -->
    <param name="max_opening_px" value="150"/>
  </component>

  <component id="stereo" type="tracking.stereo_translate">
    <param name="reference_side" value="left"/>
  </component>
  <connect from="tracker.grasp" to="stereo.grasp"/>

  <!-- The generator computes its target once: give it the right grasp once the stereo
       correspondence is consistent (same rows in both images) and steady: a nearly square object
       may be matched a quarter turn off while the grasp is still searched again each cycle. -->
  <component id="gate" type="mission.stereo_gate"/>
  <connect from="stereo.grasp" to="gate.right_grasp"/>
  <connect from="stereo.points" to="gate.points"/>
  <connect from="tracker.grasp" to="gate.left_grasp"/>

  <component id="generator" type="control.target_generator"/>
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
