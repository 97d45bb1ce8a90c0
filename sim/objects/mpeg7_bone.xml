<!-- An MPEG-7 CE-Shape-1 silhouette (Bone-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_bone" description="a dog's chew bone (MPEG-7 Bone-1), rubber" thickness_m="0.015" density_kg_m3="1150" friction="0.9">
  <silhouette file="silhouettes/Bone-1.png" width_m="0.10" simplify_px="1.5"/>
</object>
