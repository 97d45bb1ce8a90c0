<!-- A <component> that is never closed: tinyxml2 stops at the first malformed construct,
     so this is the only error.
     expect: 7: malformed XML: <component> is not closed, or is closed by another element's end tag
-->
<task name="unclosed">
  <component id="source" type="demo.ramp"/>
  <component id="scale" type="demo.gain">
    <param name="gain" value="2"/>
  <connect from="source.value" to="scale.in"/>
</task>
