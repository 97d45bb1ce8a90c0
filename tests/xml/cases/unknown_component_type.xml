<!-- Unknown component types: a hint for a misspelling, else where to find the known types.
     expect: 8: unknown component type 'demo.gian' for component 'scale' (did you mean 'demo.gain'?)
     expect: 11: unknown component type 'demo.lowpas' for component 'smooth' (did you mean 'demo.lowpass'?)
     expect: 12: unknown component type 'acme.frobnicate' for component 'grasp' (run 'agarre plugins' to list the known types)
-->
<task name="unknown_component_type">
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gian">
    <param name="gain" value="2"/>
  </component>
  <component id="smooth" type="demo.lowpas"/>
  <component id="grasp" type="acme.frobnicate"/>
  <connect from="source.value" to="scale.in"/>
  <connect from="scale.out" to="smooth.in"/>
</task>
