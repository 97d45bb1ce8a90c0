<!-- The end tag names another element.
     expect: 4: malformed XML: <task> is not closed, or is closed by another element's end tag
-->
<task name="mismatched">
  <component id="source" type="demo.ramp"/>
</tsak>
