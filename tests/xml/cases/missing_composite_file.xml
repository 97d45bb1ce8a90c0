<!-- A composite file that does not exist, and one that is a folder. Connections to them are
     not reported again, nor the inputs they were to feed.
     expect: 10: cannot read composite file 'behaviors/no_such_behavior.xml': no such file
     expect: 13: cannot read composite file 'behaviors': it is a directory
-->
<task name="missing_composite_file">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <component id="scale" type="demo.gain"/>
  <behavior id="filter" file="behaviors/no_such_behavior.xml">
    <param name="alpha" value="0.1"/>
  </behavior>
  <composite id="folder" file="behaviors"/>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
  <connect from="folder.out" to="scale.in"/>
</task>
