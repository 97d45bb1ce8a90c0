<!-- A connection names a component that does not exist: a hint for a misspelling, else the
     components that do. The input it was meant for is not reported as unconnected too.
     expect: 10: connection names unknown component 'sorce' (did you mean 'source'?)
     expect: 11: connection names unknown component 'camera' (components here: display, scale, source)
-->
<task name="unknown_component_in_connection">
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gain"/>
  <component id="display" type="demo.console"/>
  <connect from="sorce.value" to="scale.in"/>
  <connect from="scale.out" to="camera.image"/>
</task>
