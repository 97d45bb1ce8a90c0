<!-- One load reports every problem of a task, of every kind, not only the first.
     expect: 16: clock period must be a number of seconds in (0, 3600], got 'fast'
     expect: 31: unknown element <conect> in a task (did you mean 'connect'?)
     expect: 18: duplicate id 'source' (first used at line 17)
     expect: 20: unknown component type 'demo.gian' for component 'scale' (did you mean 'demo.gain'?)
     expect: 22: unknown parameter 'tolerence' for component 'monitor' (demo.monitor) (did you mean 'tolerance'?)
     expect: 25: parameter 'every' of component 'display' (demo.console): value 0 is out of range [1, 1000000000] (expects int [1, 1000000000])
     expect: 29: composite 'filter' (behaviors/smoother.xml) has no parameter 'alfa' (parameters: alpha, gain)
     expect: 32: component 'source' (demo.ramp) has no output 'val' (outputs: value)
     expect: 33: type mismatch: output 'image' of component 'camera' (demo.image_source) is agarre.Image, input 'in' of component 'filter/smooth' (demo.lowpass) is double
     expect: 35: input 'value' of component 'monitor' (demo.monitor) is already connected at many_errors.xml:34 (an input has one source; use an arbiter component to combine several)
     expect: 36: component 'mix' feeds itself without a delay (add delay="1" to make it a feedback connection)
     expect: 27: required input 'a' of component 'mix' (demo.sum) is not connected (connect it with <connect from="..." to="mix.a"/>)
-->
<task name="many_errors">
  <clock mode="wall" period="fast"/>
  <component id="source" type="demo.ramp"/>
  <component id="source" type="demo.ramp"/>
  <component id="camera" type="demo.image_source"/>
  <component id="scale" type="demo.gian"/>
  <component id="monitor" type="demo.monitor">
    <param name="tolerence" value="0.1"/>
  </component>
  <component id="display" type="demo.console">
    <param name="every" value="0"/>
  </component>
  <component id="mix" type="demo.sum"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="alfa" value="0.5"/>
  </behavior>
  <conect from="source.value" to="scale.in"/>
  <connect from="source.val" to="display.value"/>
  <connect from="camera.image" to="filter.in"/>
  <connect from="filter.out" to="monitor.value"/>
  <connect from="source.value" to="monitor.value"/>
  <connect from="mix.out" to="mix.b"/>
</task>
