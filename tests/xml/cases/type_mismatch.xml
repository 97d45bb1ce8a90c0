<!-- Connections between ports of different types name both types.
     expect: 13: type mismatch: output 'image' of component 'camera' (demo.image_source) is agarre.Image, input 'in' of component 'scale' (demo.gain) is double
     expect: 14: type mismatch: output 'value' of component 'source' (demo.ramp) is double, input 'image' of component 'invert' (demo.invert) is agarre.Image
     expect: 17: type mismatch: output 'exceeded' of component 'monitor' (demo.monitor) is bool, input 'b' of component 'mix' (demo.sum) is double
-->
<task name="type_mismatch">
  <component id="camera" type="demo.image_source"/>
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gain"/>
  <component id="invert" type="demo.invert"/>
  <component id="monitor" type="demo.monitor"/>
  <component id="mix" type="demo.sum"/>
  <connect from="camera.image" to="scale.in"/>
  <connect from="source.value" to="invert.image"/>
  <connect from="source.value" to="monitor.value"/>
  <connect from="source.value" to="mix.a"/>
  <connect from="monitor.exceeded" to="mix.b"/>
</task>
