<?xml version="1.0"?>
<!-- A two-component task whose recording is named by ${out} (tests/mission_report/out_option_test.cpp). -->
<task name="out_option">
  <clock mode="free" period="0.01"/>
  <run cycles="3"/>
  <component id="ramp" type="demo.ramp"/>
  <component id="rec" type="core.recorder">
    <param name="file" value="${out}/ramp.agrec"/>
  </component>
  <connect from="ramp.value" to="rec.in"/>
</task>
