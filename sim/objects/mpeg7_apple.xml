<!-- An MPEG-7 CE-Shape-1 silhouette (apple-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_apple" description="a wooden toy apple (MPEG-7 apple-1)" thickness_m="0.020" density_kg_m3="700" friction="0.7">
  <silhouette file="silhouettes/apple-1.png" width_m="0.07" simplify_px="1.5"/>
</object>
