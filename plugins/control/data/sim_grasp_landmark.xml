<?xml version="1.0"?>
<!-- The landmark segment in both images (docs/control.md, thesis §6.4.1). -->
<landmark version="1" finger_border="bottom">
  <camera name="left" p1_u_px="270.4788015589197" p1_v_px="441.50000000000006" p2_u_px="529.5000000000001" p2_v_px="441.50000000000006"/>
  <camera name="right" p1_u_px="109.50000000000003" p1_v_px="441.50000000000006" p2_u_px="367.3947056601828" p2_v_px="441.50000000000006"/>
</landmark>
