<!-- Everything after the first top-level element would be ignored without this check.
     expect: 7: a second root element <task>: a file has one, here <task> at line 4
-->
<task name="first">
  <component id="source" type="demo.ramp"/>
</task>
<task name="second">
  <component id="other" type="demo.ramp"/>
</task>
