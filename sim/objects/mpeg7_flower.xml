<!-- An MPEG-7 CE-Shape-1 silhouette (device2-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_flower" description="a flower-shaped coaster (MPEG-7 device2-1), cork" thickness_m="0.005" density_kg_m3="250" friction="0.9">
  <silhouette file="silhouettes/device2-1.png" width_m="0.075" simplify_px="1.5"/>
</object>
