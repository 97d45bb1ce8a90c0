<?xml version="1.0"?>
<!-- Demo task: a sensor, a behavior (composite) with feedback, two image branches that run
     in parallel, signals, and an actuator. Run with: agarre run tasks/demo.xml -->
<task name="demo" doc="Exercises plugins, composites, delayed feedback, parallel branches and signals.">
  <clock mode="wall" period="0.02"/>
  <run cycles="250"/>
  <executor threads="2" on_error="continue"/>

  <!-- scalar chain: ramp -> (sum with delayed feedback) -> behavior -> monitor, console -->
  <component id="source" type="demo.ramp">
    <param name="slope" value="0.0"/>
    <param name="offset" value="1.0"/>
    <param name="amplitude" value="0.2"/>
    <param name="frequency_hz" value="0.5"/>
  </component>
  <component id="mix" type="demo.sum"/>
  <behavior id="filter" file="../behaviors/smooth_and_scale.xml">
    <param name="alpha" value="0.1"/>
    <param name="gain" value="0.5"/>
  </behavior>
  <component id="damping" type="demo.gain">
    <param name="gain" value="-0.5"/>
  </component>
  <component id="monitor" type="demo.monitor">
    <param name="target" value="0.333"/>
    <param name="tolerance" value="0.05"/>
  </component>
  <component id="console" type="demo.console">
    <param name="every" value="25"/>
    <param name="label" value="filtered"/>
  </component>
  <connect from="source.value" to="mix.a"/>
  <connect from="mix.out" to="filter.in"/>
  <connect from="filter.out" to="damping.in"/>
  <connect from="damping.out" to="mix.b" delay="1"/>
  <connect from="filter.out" to="monitor.value"/>
  <connect from="filter.out" to="console.value"/>

  <!-- two independent image branches (left and right): the executor runs them in parallel -->
  <component id="left_camera" type="demo.image_source">
    <param name="camera" value="left"/>
  </component>
  <component id="right_camera" type="demo.image_source">
    <param name="camera" value="right"/>
    <param name="speed" value="-1.0"/>
  </component>
  <component id="left_invert" type="demo.invert"/>
  <component id="right_invert" type="demo.invert"/>
  <component id="left_level" type="demo.mean_level"/>
  <component id="right_level" type="demo.mean_level"/>
  <connect from="left_camera.image" to="left_invert.image"/>
  <connect from="right_camera.image" to="right_invert.image"/>
  <connect from="left_invert.image" to="left_level.image"/>
  <connect from="right_invert.image" to="right_level.image"/>
</task>
