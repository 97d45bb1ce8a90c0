<!-- The lockstep source must provide simulated time; a ramp does not.
     expect: 5: component 'source' (demo.ramp) cannot drive a lockstep clock (it provides no simulated time)
-->
<task name="lockstep_source_not_clock">
  <clock mode="lockstep" source="source"/>
  <component id="source" type="demo.ramp"/>
</task>
