<!-- An attribute given twice is not XML.
     expect: 5: malformed XML: bad attribute in <component>: write each attribute once, as name="value"
-->
<task name="duplicate_attribute">
  <component id="source" type="demo.ramp" id="other"/>
</task>
