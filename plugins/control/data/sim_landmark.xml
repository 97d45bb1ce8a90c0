<?xml version="1.0"?>
<!-- A landmark segment for the simulated stereo head (sim_stereo_head.xml): a 4 cm segment from
     (0.01, 0.06, 0.2) m to (0.05, 0.06, 0.2) m in the left camera frame, 20 cm in front of the
     cameras, parallel to the images' u axis near the bottom border, where the fingers are.
     What agarre-landmark writes for a template seen there (docs/control.md); used by the
     control plugin's contract test and as an example. -->
<landmark version="1" finger_border="bottom">
  <camera name="left" p1_u_px="352.8333333333333" p1_v_px="439.5" p2_u_px="486.1666666666667" p2_v_px="439.5"/>
  <camera name="right" p1_u_px="152.8333333333333" p1_v_px="439.5" p2_u_px="286.1666666666667" p2_v_px="439.5"/>
</landmark>
