<!-- An MPEG-7 CE-Shape-1 silhouette (jar-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_jar" description="a jar seen from the side (MPEG-7 jar-1), glass-filled plastic" thickness_m="0.020" density_kg_m3="900" friction="0.6">
  <silhouette file="silhouettes/jar-1.png" width_m="0.08" simplify_px="1.5"/>
</object>
