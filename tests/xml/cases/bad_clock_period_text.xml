<!-- A clock period given in words, not in seconds.
     expect: 5: clock period must be a number of seconds in (0, 3600], got '20ms'
-->
<task name="bad_clock_period_text">
  <clock mode="free" period="20ms"/>
  <component id="source" type="demo.ramp"/>
</task>
