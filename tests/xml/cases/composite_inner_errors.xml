<!-- Errors inside a composite are reported at the composite file's own lines, with the
     component's path in the task ('filter/smooth').
     expect: behaviors/broken_inner.xml:8: unknown element <sensor> in a composite (valid elements: input, output, param, component, composite, connect)
     expect: behaviors/broken_inner.xml:10: parameter 'alpha' of component 'filter/smooth' (demo.lowpass): value 2 is out of range [0, 1] (expects double [0, 1])
     expect: behaviors/broken_inner.xml:12: unknown component type 'demo.gian' for component 'filter/scale' (did you mean 'demo.gain'?)
     expect: behaviors/broken_inner.xml:14: required input 'a' of component 'filter/mix' (demo.sum) is not connected (connect it with <connect from="..." to="mix.a"/>)
     expect: behaviors/broken_inner.xml:16: component 'filter/smooth' (demo.lowpass) has no output 'otu' (did you mean 'out'?)
-->
<task name="composite_inner_errors">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/broken_inner.xml">
    <param name="alpha" value="0.5"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
