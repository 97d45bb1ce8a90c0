<!-- Required inputs left unconnected. An input a composite exports is the composite's input,
     reported where the composite is used; optional inputs may stay unconnected.
     expect: 9: required input 'in' of component 'scale' (demo.gain) is not connected (connect it with <connect from="..." to="scale.in"/>)
     expect: 10: required input 'a' of component 'mix' (demo.sum) is not connected (connect it with <connect from="..." to="mix.a"/>)
     expect: 12: required input 'in' of composite 'filter' (behaviors/smoother.xml) is not connected (connect it with <connect from="..." to="filter.in"/>)
-->
<task name="unconnected_required_input">
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gain"/>
  <component id="mix" type="demo.sum"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="gain" value="1"/>
  </behavior>
  <connect from="source.value" to="mix.b"/>
  <connect from="filter.out" to="display.value"/>
</task>
