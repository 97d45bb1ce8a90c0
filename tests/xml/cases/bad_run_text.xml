<!-- Run limits written in words or with units.
     expect: 6: cycles must be a whole number >= 0, got '1.5'
     expect: 6: duration must be a positive number of seconds, got '10s'
-->
<task name="bad_run_text">
  <run cycles="1.5" duration="10s"/>
  <component id="source" type="demo.ramp"/>
</task>
