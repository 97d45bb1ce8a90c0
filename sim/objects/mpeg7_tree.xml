<!-- An MPEG-7 CE-Shape-1 silhouette (tree-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_tree" description="a toy fir tree (MPEG-7 tree-1), wood" thickness_m="0.015" density_kg_m3="700" friction="0.7">
  <silhouette file="silhouettes/tree-1.png" width_m="0.09" simplify_px="1.5"/>
</object>
