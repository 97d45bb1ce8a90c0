<!-- Run limits: cycles is a whole number >= 0, duration a positive number of seconds.
     expect: 6: cycles must be a whole number >= 0, got '-5'
     expect: 6: duration must be a positive number of seconds, got '0'
-->
<task name="bad_run">
  <run cycles="-5" duration="0"/>
  <component id="source" type="demo.ramp"/>
</task>
