<?xml version="1.0"?>
<!-- The default mission (grasp_mission.xml) with the floating gripper of sim/scenes/floating.xml:
     no arm, the gripper follows the screw exactly; for fast tests.
       agarre run tasks/grasp_mission_floating.xml -->
<task extends="grasp_mission.xml" name="grasp_mission_floating" doc="The default grasp mission with the floating gripper (fast tests).">
  <set param="sim.scene" value="sim/scenes/floating.xml"/>
</task>
