<?xml version="1.0"?>
<!-- A valid task that the extends_* cases extend: a ramp, the smoother behavior, a console. -->
<task name="filter_task">
  <clock mode="free"/>
  <run cycles="10"/>
  <component id="source" type="demo.ramp"/>
  <component id="display" type="demo.console"/>
  <behavior id="filter" file="../behaviors/smoother.xml">
    <param name="gain" value="2"/>
  </behavior>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="display.value"/>
</task>
