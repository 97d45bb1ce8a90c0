<!-- An input has one source. Two connections into it name the first one.
     expect: 11: input 'in' of component 'scale' (demo.gain) is already connected at input_connected_twice.xml:10 (an input has one source; use an arbiter component to combine several)
     expect: 13: input 'value' of component 'display' (demo.console) is already connected at input_connected_twice.xml:12 (an input has one source; use an arbiter component to combine several)
-->
<task name="input_connected_twice">
  <component id="source" type="demo.ramp"/>
  <component id="other" type="demo.ramp"/>
  <component id="scale" type="demo.gain"/>
  <component id="display" type="demo.console"/>
  <connect from="source.value" to="scale.in"/>
  <connect from="other.value" to="scale.in"/>
  <connect from="scale.out" to="display.value"/>
  <connect from="scale.out" to="display.value" delay="1"/>
</task>
