<!-- An MPEG-7 CE-Shape-1 silhouette (device4-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_rounded_triangle" description="a guitar-pick-like rounded triangle (MPEG-7 device4-1), POM" thickness_m="0.005" density_kg_m3="1410" friction="0.5">
  <silhouette file="silhouettes/device4-1.png" width_m="0.06" simplify_px="1.5"/>
</object>
