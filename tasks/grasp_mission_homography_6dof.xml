<?xml version="1.0"?>
<!-- The default mission (grasp_mission.xml) with the homography translation (thesis §5.3.3) and
     the 6-d.o.f. control law (eq. 6.6): the arm may tilt the cameras; the lift and final close
     still assume the tool points down. -->
<task extends="grasp_mission.xml" name="grasp_mission_homography_6dof" doc="The grasp mission with homography tracking and the 6-d.o.f. law.">
  <set param="mission.translation" value="homography"/>
  <set param="mission.dof" value="6"/>
</task>
