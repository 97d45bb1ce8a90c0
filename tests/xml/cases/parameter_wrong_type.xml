<!-- Values that are not of the parameter's type; the hint says what is expected.
     expect: 9: parameter 'gain' of component 'g' (demo.gain): value 'two' is not a number (expects double [-1000000, 1000000])
     expect: 12: parameter 'width' of component 'camera' (demo.image_source): value '12.5' is not an integer (expects int [8, 8192] px)
     expect: 15: parameter 'every' of component 'display' (demo.console): value '' is not an integer (expects int [1, 1000000000])
-->
<task name="parameter_wrong_type">
  <component id="source" type="demo.ramp"/>
  <component id="g" type="demo.gain">
    <param name="gain" value="two"/>
  </component>
  <component id="camera" type="demo.image_source">
    <param name="width" value="12.5"/>
  </component>
  <component id="display" type="demo.console">
    <param name="every" value=""/>
  </component>
  <connect from="source.value" to="g.in"/>
  <connect from="g.out" to="display.value"/>
</task>
