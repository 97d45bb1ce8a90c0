<!-- An MPEG-7 CE-Shape-1 silhouette (spoon-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_spoon" description="a wooden spoon (MPEG-7 spoon-1)" thickness_m="0.010" density_kg_m3="700" friction="0.7">
  <silhouette file="silhouettes/spoon-1.png" width_m="0.14" simplify_px="1.5"/>
</object>
