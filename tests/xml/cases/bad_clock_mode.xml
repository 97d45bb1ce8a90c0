<!-- Clock modes are wall, free and lockstep.
     expect: 5: unknown clock mode 'wal' (did you mean 'wall'?)
-->
<task name="bad_clock_mode">
  <clock mode="wal" period="0.01"/>
  <component id="source" type="demo.ramp"/>
</task>
