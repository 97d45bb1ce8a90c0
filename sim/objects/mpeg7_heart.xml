<!-- An MPEG-7 CE-Shape-1 silhouette (Heart-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_heart" description="a heart-shaped cookie cutter blank (MPEG-7 Heart-1), ABS" thickness_m="0.010" density_kg_m3="1050" friction="0.6">
  <silhouette file="silhouettes/Heart-1.png" width_m="0.06" simplify_px="1.5"/>
</object>
