<!-- <set behavior file> reads the new file relative to the file that holds the <set>; a file
     that cannot be read is an error there, and the behavior's connections are not reported again.
     expect: 13: cannot read composite file 'behaviors/no_such.xml': no such file
-->
<task name="set_behavior_missing_file">
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="behaviors/smoother.xml">
    <param name="gain" value="2"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
  <set behavior="filter" file="behaviors/no_such.xml"/>
</task>
