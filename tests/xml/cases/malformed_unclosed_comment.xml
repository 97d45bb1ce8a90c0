<!-- A comment inside the task that never ends.
     expect: 6: malformed XML: a comment is not closed
-->
<task name="unclosed_comment">
  <component id="source" type="demo.ramp"/>
  <!-- the scale stage was removed
</task>
