<!-- Components and composites share one namespace per task or composite.
     expect: 7: duplicate id 'source' (first used at line 6)
     expect: 10: duplicate id 'source' (first used at line 6)
-->
<task name="duplicate_id">
  <component id="source" type="demo.ramp"/>
  <component id="source" type="demo.ramp">
    <param name="slope" value="2"/>
  </component>
  <behavior id="source" file="behaviors/smoother.xml"/>
</task>
