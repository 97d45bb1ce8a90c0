<!-- An output the component does not have: a hint for a misspelling, else its outputs.
     expect: 13: component 'source' (demo.ramp) has no output 'valeu' (did you mean 'value'?)
     expect: 14: component 'camera' (demo.image_source) has no output 'frame' (outputs: image)
     expect: 15: component 'display' (demo.console) has no output 'out' (it has no outputs)
-->
<task name="unknown_output_port">
  <component id="source" type="demo.ramp"/>
  <component id="camera" type="demo.image_source"/>
  <component id="scale" type="demo.gain"/>
  <component id="level" type="demo.mean_level"/>
  <component id="display" type="demo.console"/>
  <component id="other" type="demo.console"/>
  <connect from="source.valeu" to="scale.in"/>
  <connect from="camera.frame" to="level.image"/>
  <connect from="display.out" to="other.value"/>
</task>
