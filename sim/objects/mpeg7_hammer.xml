<!-- An MPEG-7 CE-Shape-1 silhouette (hammer-2.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_hammer" description="a small hammer (MPEG-7 hammer-2), mostly wooden handle" thickness_m="0.012" density_kg_m3="1500" friction="0.6">
  <silhouette file="silhouettes/hammer-2.png" width_m="0.14" simplify_px="1.5"/>
</object>
