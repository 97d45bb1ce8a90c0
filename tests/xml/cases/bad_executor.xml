<!-- Executor settings: threads from 1 to 64, on_error 'continue' or 'stop'.
     expect: 6: threads must be a whole number from 1 to 64, got '0'
     expect: 6: on_error must be 'continue' or 'stop', got 'halt'
-->
<task name="bad_executor">
  <executor threads="0" on_error="halt"/>
  <component id="source" type="demo.ramp"/>
</task>
