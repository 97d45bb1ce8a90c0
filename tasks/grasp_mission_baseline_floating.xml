<?xml version="1.0"?>
<!-- The floating-gripper mission (grasp_mission_floating.xml) with a baseline grasp instead of the
     thesis's grasp search and tracking (issue 8, the grasp campaign; plugin agarre_baseline): the
     mission's approach is the baseline's (baseline.grasp in the tracker's place).
       agarre run tasks/grasp_mission_baseline_floating.xml, option set mission/approach.method=antipodal
     method: naive (across the minimum-inertia axis at the centroid) or antipodal (force-closure
     sampler). -->
<task extends="grasp_mission_floating.xml" name="grasp_mission_baseline_floating" doc="The floating-gripper grasp mission with a baseline grasp (naive or antipodal) instead of the thesis's.">
  <set behavior="mission/approach" file="../plugins/mission/baselines/behaviors/grasp_approach_baseline.xml"/>
  <set param="mission/approach.method" value="naive"/>
</task>
