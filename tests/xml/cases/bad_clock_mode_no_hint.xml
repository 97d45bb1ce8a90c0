<!-- A clock mode far from every valid one lists them.
     expect: 5: unknown clock mode 'realtime' (valid modes: wall, free, lockstep)
-->
<task name="bad_clock_mode_no_hint">
  <clock mode="realtime"/>
  <component id="source" type="demo.ramp"/>
</task>
