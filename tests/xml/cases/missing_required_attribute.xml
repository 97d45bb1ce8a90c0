<!-- Required attributes that are absent or empty. The connection without 'to' connects
     nothing, so the scale's input is not connected either.
     expect: 13: <component> needs a non-empty 'type' attribute
     expect: 14: <component> needs a non-empty 'id' attribute
     expect: 16: <param> needs a 'value' attribute
     expect: 17: <param> needs a non-empty 'name' attribute
     expect: 19: <connect> needs a non-empty 'to' attribute
     expect: 20: <plugins> needs a non-empty 'path' attribute
     expect: 21: <composite> needs a non-empty 'file' attribute
     expect: 15: required input 'in' of component 'scale' (demo.gain) is not connected (connect it with <connect from="..." to="scale.in"/>)
-->
<task name="missing_required_attribute">
  <component id="source"/>
  <component id="" type="demo.ramp"/>
  <component id="scale" type="demo.gain">
    <param name="gain"/>
    <param value="2"/>
  </component>
  <connect from="source.value"/>
  <plugins/>
  <composite id="filter"/>
</task>
