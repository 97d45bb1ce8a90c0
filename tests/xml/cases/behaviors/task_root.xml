<?xml version="1.0"?>
<!-- A task file, not a composite: composite_wrong_root.xml includes it as a behavior. -->
<task name="task_root">
  <component id="scale" type="demo.gain"/>
</task>
