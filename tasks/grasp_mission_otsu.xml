<?xml version="1.0"?>
<!-- The default mission (grasp_mission.xml) with Otsu's threshold (vision.binarize_otsu) in both
     primary perceptions instead of the histogram valley of thesis §4.2.1: the same ports and
     parameters but the histogram's. -->
<task extends="grasp_mission.xml" name="grasp_mission_otsu" doc="The grasp mission with Otsu's threshold instead of the histogram valley.">
  <set param="left_perception.binarizer" value="vision.binarize_otsu"/>
  <set param="right_perception.binarizer" value="vision.binarize_otsu"/>
</task>
