<!-- The lockstep source must be a component of the task.
     expect: 5: lockstep clock source 'simulaton' is not a component of this task (did you mean 'simulation'?)
-->
<task name="lockstep_unknown_source">
  <clock mode="lockstep" source="simulaton"/>
  <component id="simulation" type="demo.ramp"/>
</task>
