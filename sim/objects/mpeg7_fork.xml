<!-- An MPEG-7 CE-Shape-1 silhouette (fork-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_fork" description="a dinner fork (MPEG-7 fork-1), steel" thickness_m="0.004" density_kg_m3="7850" friction="0.5">
  <silhouette file="silhouettes/fork-1.png" width_m="0.13" simplify_px="2.0"/>
</object>
