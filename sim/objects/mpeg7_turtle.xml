<!-- An MPEG-7 CE-Shape-1 silhouette (turtle-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_turtle" description="a toy turtle (MPEG-7 turtle-1), wood" thickness_m="0.015" density_kg_m3="700" friction="0.7">
  <silhouette file="silhouettes/turtle-1.png" width_m="0.09" simplify_px="2.0"/>
</object>
