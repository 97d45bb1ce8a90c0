<!-- Too many threads.
     expect: 5: threads must be a whole number from 1 to 64, got '65'
-->
<task name="bad_executor_threads">
  <executor threads="65" on_error="stop"/>
  <component id="source" type="demo.ramp"/>
</task>
