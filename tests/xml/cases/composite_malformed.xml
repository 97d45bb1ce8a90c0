<!-- A composite file that is not well-formed XML: the error names that file and line.
     expect: behaviors/malformed.xml:5: malformed XML: <component> is not closed, or is closed by another element's end tag
-->
<task name="composite_malformed">
  <component id="source" type="demo.ramp"/>
  <behavior id="filter" file="behaviors/malformed.xml"/>
  <connect from="source.value" to="filter.in"/>
</task>
