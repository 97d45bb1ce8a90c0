<!-- --set overrides of parameters that do not exist: of a composite (checked against its
     exported parameters) and of a component (checked against its type's parameters).
     set: filter.gian=2
     set: filter.cutoff=2
     set: display.evry=5
     expect: set filter.gian=2: composite 'filter' has no parameter 'gian' (did you mean 'gain'?)
     expect: set filter.cutoff=2: composite 'filter' has no parameter 'cutoff' (parameters: alpha, gain)
     expect: set display.evry=5: unknown parameter 'evry' for component 'display' (demo.console) (did you mean 'every'?)
-->
<task name="override_unknown_parameter">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="gain" value="2"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
