<!-- --set values are checked like values in the file: type and range, through composites too.
     set: filter.alpha=1.5
     set: display.every=often
     set: filter/scale.gain=2
     expect: set filter.alpha=1.5: parameter 'alpha' of component 'filter/smooth' (demo.lowpass): value 1.5 is out of range [0, 1] (expects double [0, 1])
     expect: set display.every=often: parameter 'every' of component 'display' (demo.console): value 'often' is not an integer (expects int [1, 1000000000])
-->
<task name="override_bad_value">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="gain" value="2"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
