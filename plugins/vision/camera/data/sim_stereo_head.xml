<?xml version="1.0"?>
<!-- The stereo head of the simulated arm (docs/calibration.md). Chosen values, not measured:
     640x480 images, f = 4 mm, 6 um square pixels (fx = fy = 666.67 px), principal point at the
     image centre, baseline 6 cm, optical axes parallel to the gripper's approach axis Z_e.
     Each <configuration> is ^cT_e (eq. 4.19): the end-effector origin seen from camera c.
     The cameras sit 10 cm behind the end-effector origin along Z_e, 5 cm off the approach axis
     towards -Y_e, 3 cm either side of it along X_e. -->
<stereo_head version="1" name="simulated stereo head" baseline_m="0.06">
  <camera name="left">
    <intrinsics u0_px="319.5" v0_px="239.5" f_m="0.004" ku="1" kv="1" du_m="6e-6" dv_m="6e-6"/>
    <image width_px="640" height_px="480"/>
    <configuration tx_m="0.03" ty_m="0.05" tz_m="0.1" alpha_rad="0"/>
  </camera>
  <camera name="right">
    <intrinsics u0_px="319.5" v0_px="239.5" f_m="0.004" ku="1" kv="1" du_m="6e-6" dv_m="6e-6"/>
    <image width_px="640" height_px="480"/>
    <configuration tx_m="-0.03" ty_m="0.05" tz_m="0.1" alpha_rad="0"/>
  </camera>
</stereo_head>
