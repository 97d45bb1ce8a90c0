<?xml version="1.0"?>
<!-- The default scene with the floating gripper instead of the arm (fast tests). -->
<scene version="1" name="floating gripper scene" seed="7">
  <physics time_step_s="0.004" solver_iterations="150"/>
  <table size_x_m="1.4" size_y_m="1.0" centre_x_m="0.35" centre_y_m="0" friction="0.8" grey="0.3"
         texture="noise" texture_contrast="0.25" texture_scale_m="0.03"/>
  <robot mode="floating" start_tcp_m="0.45 0 0.30"/>
  <gripper start_opening_m="0.09" max_force_n="6"/>
  <stereo_head noise_sigma="1"/>
  <object file="../objects/toy_fish.xml" x_m="0.45" y_m="0.05" yaw_rad="0.3"/>
</scene>
