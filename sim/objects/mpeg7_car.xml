<!-- An MPEG-7 CE-Shape-1 silhouette (personal_car-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_car" description="a toy car (MPEG-7 personal_car-1), ABS" thickness_m="0.020" density_kg_m3="600" friction="0.6">
  <silhouette file="silhouettes/personal_car-1.png" width_m="0.12" simplify_px="1.5"/>
</object>
