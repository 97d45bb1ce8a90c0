<!-- A lockstep clock follows the simulated time of a component named by 'source'.
     expect: 5: a lockstep clock needs a 'source' attribute naming the component that provides simulated time
-->
<task name="lockstep_without_source">
  <clock mode="lockstep" period="0.01"/>
  <component id="source" type="demo.ramp"/>
</task>
