<!-- An MPEG-7 CE-Shape-1 silhouette (cup-7.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_cup" description="a mug seen from the side (MPEG-7 cup-7) with its handle hole, ceramic" thickness_m="0.020" density_kg_m3="2300" friction="0.7">
  <silhouette file="silhouettes/cup-7.png" width_m="0.08" simplify_px="1.5"/>
</object>
