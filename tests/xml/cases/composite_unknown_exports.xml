<!-- A task uses inputs, outputs and parameters that its composite does not export.
     expect: 12: composite 'filter' (behaviors/smoother.xml) has no parameter 'gian' (did you mean 'gain'?)
     expect: 13: composite 'filter' (behaviors/smoother.xml) has no parameter 'cutoff_hz' (parameters: alpha, gain)
     expect: 15: composite 'filter' (behaviors/smoother.xml) has no input 'inn' (did you mean 'in'?)
     expect: 16: composite 'filter' (behaviors/smoother.xml) has no output 'smoothed' (outputs: out)
     expect: 11: required input 'in' of composite 'filter' (behaviors/smoother.xml) is not connected (connect it with <connect from="..." to="filter.in"/>)
-->
<task name="composite_unknown_exports">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="gian" value="2"/>
    <param name="cutoff_hz" value="5"/>
  </behavior>
  <connect from="source.value" to="filter.inn"/>
  <connect from="filter.smoothed" to="display.value"/>
</task>
