<!-- An input the component does not have: a hint for a misspelling, else its inputs. The
     misspelt connection does not connect the real input, which is reported on its own line.
     expect: 13: component 'scale' (demo.gain) has no input 'inn' (did you mean 'in'?)
     expect: 15: component 'mix' (demo.sum) has no input 'c' (did you mean 'a'?)
     expect: 16: component 'camera' (demo.image_source) has no input 'trigger' (it has no inputs)
     expect: 10: required input 'in' of component 'scale' (demo.gain) is not connected (connect it with <connect from="..." to="scale.in"/>)
-->
<task name="unknown_input_port">
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gain"/>
  <component id="mix" type="demo.sum"/>
  <component id="camera" type="demo.image_source"/>
  <connect from="source.value" to="scale.inn"/>
  <connect from="source.value" to="mix.a"/>
  <connect from="source.value" to="mix.c"/>
  <connect from="source.value" to="camera.trigger"/>
</task>
