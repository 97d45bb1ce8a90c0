<!-- Attribute values need quotes.
     expect: 6: malformed XML: bad attribute in <component>: write each attribute once, as name="value"
-->
<task name="unquoted">
  <component id="source" type="demo.ramp"/>
  <component id=scale type="demo.gain"/>
</task>
