<!-- A file included as a composite must hold a <composite> or a <behavior>.
     expect: behaviors/task_root.xml:3: the root element is <task>, a composite file needs <composite> or <behavior>
-->
<task name="composite_wrong_root">
  <component id="source" type="demo.ramp"/>
  <behavior id="filter" file="behaviors/task_root.xml"/>
  <connect from="source.value" to="filter.in"/>
</task>
