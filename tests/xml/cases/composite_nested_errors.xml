<!-- Composites nest: errors at each level name that level's file and line, and paths name
     the components through every level ('outer/first/level'). An error in the inner file is
     reported once per use, since each use is a component of its own. The input the misspelt
     connection was meant for is not reported as unconnected.
     expect: behaviors/nested_outer.xml:7: composite 'first' (nested_inner.xml) has no parameter 'gian' (did you mean 'gain'?)
     expect: behaviors/nested_outer.xml:10: composite 'first' (nested_inner.xml) has no output 'outt' (did you mean 'out'?)
     expect: behaviors/nested_inner.xml:11: type mismatch: output 'out' of component 'outer/first/scale' (demo.gain) is double, input 'image' of component 'outer/first/level' (demo.mean_level) is agarre.Image
     expect: behaviors/nested_inner.xml:11: type mismatch: output 'out' of component 'outer/second/scale' (demo.gain) is double, input 'image' of component 'outer/second/level' (demo.mean_level) is agarre.Image
-->
<task name="composite_nested_errors">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <composite id="outer" file="behaviors/nested_outer.xml">
    <param name="gain" value="3"/>
  </composite>
  <connect from="source.value" to="outer.in"/>
  <connect from="outer.out" to="display.value"/>
</task>
