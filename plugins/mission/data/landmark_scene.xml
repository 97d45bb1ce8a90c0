<?xml version="1.0"?>
<!-- The off-line set-up of algorithm 6.1 (thesis §6.4.5) in the simulator: the floating gripper
     pointing down with its tool centre point 15 cm above the table (the approach height at
     which the grasp approach of tasks/grasp_mission.xml stops, short of the grasp), and the
     template card on the table, centred between the cameras along X_e, its far long side 25 mm
     towards +Y_e (world -Y, yaw 0), where it is seen just above the images' bottom border, the
     border the fingers are next to. The same table and light as sim/scenes/default.xml; no
     camera noise. Rendered by scripts/make_sim_landmark.sh. -->
<scene version="1" name="landmark template set-up" seed="1">
  <physics time_step_s="0.004" solver_iterations="120"/>
  <table size_x_m="1.4" size_y_m="1.0" centre_x_m="0.35" centre_y_m="0" friction="0.8" grey="0.3"
         texture="noise" texture_contrast="0.25" texture_scale_m="0.03"/>
  <light direction="-0.3 0.2 1" intensity="0.75" ambient="0.3"/>
  <robot mode="floating" start_tcp_m="0.45 0 0.15" start_yaw_rad="0"/>
  <gripper start_opening_m="0.09" max_force_n="6"/>
  <stereo_head calibration="../../vision/camera/data/sim_stereo_head.xml" noise_sigma="0" msaa="4"/>
  <object file="landmark_template.xml" x_m="0.45" y_m="-0.005" yaw_rad="0" grey="0.85"/>
</scene>
