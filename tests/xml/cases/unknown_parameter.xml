<!-- Parameters a component does not declare: a hint for a misspelling, else its parameters.
     expect: 9: unknown parameter 'gian' for component 'g' (demo.gain) (did you mean 'gain'?)
     expect: 12: unknown parameter 'colour' for component 'camera' (demo.image_source) (parameters: width, height, radius, speed, camera)
     expect: 15: unknown parameter 'speed' for component 'mix' (demo.sum) (it has no parameters)
-->
<task name="unknown_parameter">
  <component id="source" type="demo.ramp"/>
  <component id="g" type="demo.gain">
    <param name="gian" value="2"/>
  </component>
  <component id="camera" type="demo.image_source">
    <param name="colour" value="red"/>
  </component>
  <component id="mix" type="demo.sum">
    <param name="speed" value="1"/>
  </component>
  <connect from="source.value" to="g.in"/>
  <connect from="g.out" to="mix.a"/>
</task>
