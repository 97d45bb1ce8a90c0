<!-- A clock period is a number of seconds in (0, 3600].
     expect: 5: clock period must be a number of seconds in (0, 3600], got '0'
-->
<task name="bad_clock_period">
  <clock mode="wall" period="0"/>
  <component id="source" type="demo.ramp"/>
</task>
