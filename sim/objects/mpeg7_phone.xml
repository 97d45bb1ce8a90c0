<!-- An MPEG-7 CE-Shape-1 silhouette (cellular_phone-1.png) scaled to a graspable size (thesis §1.2.1). -->
<object name="mpeg7_phone" description="a mobile phone (MPEG-7 cellular_phone-1)" thickness_m="0.015" density_kg_m3="1200" friction="0.6">
  <silhouette file="silhouettes/cellular_phone-1.png" width_m="0.11" simplify_px="1.5"/>
</object>
