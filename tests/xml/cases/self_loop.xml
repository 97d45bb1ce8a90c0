<!-- A component feeding its own input without a delay; with delay="1" it is legal.
     expect: 11: component 'mix' feeds itself without a delay (add delay="1" to make it a feedback connection)
     expect: 12: component 'scale' feeds itself without a delay (add delay="1" to make it a feedback connection)
-->
<task name="self_loop">
  <component id="source" type="demo.ramp"/>
  <component id="mix" type="demo.sum"/>
  <component id="scale" type="demo.gain"/>
  <component id="held" type="demo.sum"/>
  <connect from="source.value" to="mix.a"/>
  <connect from="mix.out" to="mix.b"/>
  <connect from="scale.out" to="scale.in"/>
  <connect from="source.value" to="held.a"/>
  <connect from="held.out" to="held.b" delay="1"/>
</task>
