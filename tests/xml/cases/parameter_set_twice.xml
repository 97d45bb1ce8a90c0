<!-- A parameter given twice in one element: the second would silently win.
     expect: 9: parameter 'gain' is set twice (first at line 8)
     expect: 14: parameter 'alpha' is set twice (first at line 12)
-->
<task name="parameter_set_twice">
  <component id="source" type="demo.ramp"/>
  <component id="g" type="demo.gain">
    <param name="gain" value="2"/>
    <param name="gain" value="3"/>
  </component>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="alpha" value="0.1"/>
    <param name="gain" value="1"/>
    <param name="alpha" value="0.3"/>
  </behavior>
  <connect from="source.value" to="g.in"/>
  <connect from="g.out" to="filter.in"/>
</task>
