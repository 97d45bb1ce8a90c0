<!-- Two loops without a delay, each named once with its connections; a component fed by a
     loop ('display', declared first) is not a loop itself. The delayed loop is legal.
     expect: 17: cycle without delay: mix.out -> smooth.out -> scale.out -> mix (connections at cycle_without_delay.xml:17, cycle_without_delay.xml:18, cycle_without_delay.xml:19) (mark one connection of the loop with delay="1")
     expect: 21: cycle without delay: left.out -> right.out -> left (connections at cycle_without_delay.xml:21, cycle_without_delay.xml:22) (mark one connection of the loop with delay="1")
-->
<task name="cycle_without_delay">
  <component id="display" type="demo.console"/>
  <component id="source" type="demo.ramp"/>
  <component id="mix" type="demo.sum"/>
  <component id="smooth" type="demo.lowpass"/>
  <component id="scale" type="demo.gain"/>
  <component id="left" type="demo.gain"/>
  <component id="right" type="demo.gain"/>
  <component id="fmix" type="demo.sum"/>
  <component id="fgain" type="demo.gain"/>
  <connect from="source.value" to="mix.a"/>
  <connect from="mix.out" to="smooth.in"/>
  <connect from="smooth.out" to="scale.in"/>
  <connect from="scale.out" to="mix.b"/>
  <connect from="scale.out" to="display.value"/>
  <connect from="left.out" to="right.in"/>
  <connect from="right.out" to="left.in"/>
  <connect from="source.value" to="fmix.a"/>
  <connect from="fmix.out" to="fgain.in"/>
  <connect from="fgain.out" to="fmix.b" delay="1"/>
</task>
