<!-- Each end of a connection is "component.port".
     expect: 11: 'from' must be 'component.port', got 'source'
     expect: 12: 'to' must be 'component.port', got 'scale.in.x'
     expect: 13: 'from' must be 'component.port', got '.value'
     expect: 13: 'to' must be 'component.port', got 'scale.'
     expect: 10: required input 'in' of component 'scale' (demo.gain) is not connected (connect it with <connect from="..." to="scale.in"/>)
-->
<task name="bad_endpoint">
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gain"/>
  <connect from="source" to="scale.in"/>
  <connect from="source.value" to="scale.in.x"/>
  <connect from=".value" to="scale."/>
</task>
