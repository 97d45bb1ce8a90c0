<?xml version="1.0"?>
<!-- Writes the recording that the contract test of core.replay plays back: a ramp plus a
     sine, recorded by core.recorder. The file name comes from the command line:
       agarre run record_ramp.xml --clock free --set recorder.file=ramp.agrec -->
<task name="record_ramp" doc="Records a demo ramp for the core.replay contract test.">
  <clock mode="free" period="0.04"/>
  <run cycles="40"/>
  <component id="source" type="demo.ramp">
    <param name="slope" value="0.5"/>
    <param name="amplitude" value="0.25"/>
    <param name="frequency_hz" value="2"/>
  </component>
  <component id="recorder" type="core.recorder">
    <param name="source" value="source.value"/>
  </component>
  <connect from="source.value" to="recorder.in"/>
</task>
