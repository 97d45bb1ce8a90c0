<?xml version="1.0"?>
<!-- A head that is not ideal: non-square pixels (ku != 1), a second camera with its own
     principal point, a configuration with all six RPY parameters and a measured ^rT_l. -->
<stereo_head version="1" name="bench head" baseline_m="0.1">
  <camera name="left">
    <intrinsics u0_px="330" v0_px="250" f_m="0.006" ku="1.2" kv="1" du_m="1e-5" dv_m="1e-5"/>
    <image width_px="640" height_px="480"/>
    <configuration tx_m="0.05" ty_m="0.04" tz_m="0.12" alpha_rad="0.1" beta_rad="0.02" gamma_rad="-0.03"/>
  </camera>
  <camera name="right">
    <intrinsics u0_px="310" v0_px="250" f_m="0.006" ku="1.2" du_m="1e-5" dv_m="1e-5"/>
    <image width_px="640" height_px="480"/>
    <configuration tx_m="-0.05" ty_m="0.04" tz_m="0.12" alpha_rad="0.1"/>
  </camera>
  <right_from_left tx_m="-0.1" ty_m="0" tz_m="0.001" beta_rad="0.002"/>
</stereo_head>
