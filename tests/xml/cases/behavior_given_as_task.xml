<!-- A behavior file given where a task is expected.
     expect: 4: the root element is <behavior>, a task file needs <task>
-->
<behavior name="not_a_task">
  <component id="scale" type="demo.gain"/>
</behavior>
