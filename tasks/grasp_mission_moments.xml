<?xml version="1.0"?>
<!-- The default mission (grasp_mission.xml) with the grasp tracked and translated to the right
     image by the second-order moments (thesis §5.3.2; 4 d.o.f.), the thesis's own choice. -->
<task extends="grasp_mission.xml" name="grasp_mission_moments" doc="The grasp mission with the moments translation (thesis §5.3.2).">
  <set param="mission.translation" value="moments"/>
</task>
