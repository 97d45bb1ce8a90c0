<!-- A composite's exported parameters map to an unknown component, to a parameter its
     component does not have, and to a parameter its inner composite does not export. Each is
     a mistake in the composite file, reported there whether or not the task sets a value.
     expect: behaviors/param_targets.xml:6: parameter 'alpha' maps to unknown component 'smoother' (components here: inner, scale)
     expect: behaviors/param_targets.xml:7: parameter 'gain' maps to 'scale.gian', but demo.gain has no parameter 'gian' (did you mean 'gain'?)
     expect: behaviors/param_targets.xml:8: composite 'inner' (smoother.xml) has no parameter 'gian' (did you mean 'gain'?)
-->
<task name="composite_param_unknown_target">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/param_targets.xml">
    <param name="alpha" value="0.5"/>
    <param name="limit" value="3"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
