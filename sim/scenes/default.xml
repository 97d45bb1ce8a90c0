<?xml version="1.0"?>
<!-- The default grasp scene (docs/sim.md): the 6-d.o.f. arm standing at the world origin, a
     toy fish (with a hole for its eye) on the table in front of it, the gripper 35 cm above the
     table pointing down, the simulated stereo head of docs/calibration.md. -->
<scene version="1" name="default grasp scene" seed="7">
  <physics time_step_s="0.004" solver_iterations="150"/>
  <table size_x_m="1.4" size_y_m="1.0" centre_x_m="0.35" centre_y_m="0" friction="0.8" grey="0.3"
         texture="noise" texture_contrast="0.25" texture_scale_m="0.03"/>
  <light direction="-0.3 0.2 1" intensity="0.75" ambient="0.3"/>
  <robot mode="arm" start_tcp_m="0.45 0 0.30" start_yaw_rad="0"/>
  <gripper start_opening_m="0.09" max_force_n="6" finger_friction="1.0"/>
  <stereo_head backend="auto" render_threads="2" noise_sigma="1" blur_sigma_px="0" exposure="1"/>
  <object file="../objects/toy_fish.xml" x_m="0.45" y_m="0.05" yaw_rad="0.3" grey="0.85"/>
</scene>
