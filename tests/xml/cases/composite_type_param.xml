<!-- A type parameter (type_of) names inner components that exist, and is given a known type: an
     unknown one is reported at the line that gave it.
     expect: behaviors/type_param.xml:7: parameter 'other_type' chooses the type of unknown component 'stag' (did you mean 'stage'?)
     expect: behaviors/type_param.xml:8: <param> has both 'to' and 'type_of' ('to' names the parameters it sets, 'type_of' the components whose type it chooses: give one)
     expect: 11: unknown component type 'demo.gian' for component 'filter/stage' (did you mean 'demo.gain'?)
-->
<task name="composite_type_param">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/type_param.xml">
    <param name="stage_type" value="demo.gian"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
