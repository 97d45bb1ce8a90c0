<!-- Values outside the parameter's valid range; the message or hint names the range.
     expect: 14: parameter 'width' of component 'camera' (demo.image_source): value 4 is out of range [8, 8192] px (expects int [8, 8192] px)
     expect: 11: parameter 'alpha' of component 'smooth' (demo.lowpass): value 1.5 is out of range [0, 1] (expects double [0, 1])
     expect: 8: parameter 'amplitude' of component 'source' (demo.ramp): value -1 is out of range >= 0 (expects double >= 0)
-->
<task name="parameter_out_of_range">
  <component id="source" type="demo.ramp">
    <param name="amplitude" value="-1"/>
  </component>
  <component id="smooth" type="demo.lowpass">
    <param name="alpha" value="1.5"/>
  </component>
  <component id="camera" type="demo.image_source">
    <param name="width" value="4"/>
  </component>
  <connect from="source.value" to="smooth.in"/>
</task>
