<?xml version="1.0"?>
<!-- A velocity command shaped by the out-of-tree `shaping` plugin: a noisy oscillating
     command (demo.ramp) loses its small deviations (shaping.deadband) and is limited
     (shaping.saturation) before it is printed (demo.console).
     Run with: AGARRE_PLUGIN_PATH=<build>/plugins agarre run tasks/shaped_command.xml -->
<task name="shaped_command" doc="Deadband and saturation on a command, from a plugin built out of tree.">
  <clock mode="wall" period="0.02"/>
  <run cycles="200"/>

  <component id="command" type="demo.ramp">
    <param name="offset" value="0.1"/>
    <param name="slope" value="0.0"/>
    <param name="amplitude" value="1.5"/>
    <param name="frequency_hz" value="0.5"/>
  </component>
  <component id="deadband" type="shaping.deadband">
    <param name="width" value="0.2"/>
  </component>
  <component id="limit" type="shaping.saturation">
    <param name="lower" value="-0.8"/>
    <param name="upper" value="0.8"/>
  </component>
  <component id="raw_console" type="demo.console">
    <param name="every" value="20"/>
    <param name="label" value="raw    "/>
  </component>
  <component id="shaped_console" type="demo.console">
    <param name="every" value="20"/>
    <param name="label" value="shaped "/>
  </component>
  <connect from="command.value" to="deadband.in"/>
  <connect from="deadband.out" to="limit.in"/>
  <connect from="command.value" to="raw_console.value"/>
  <connect from="limit.out" to="shaped_console.value"/>
</task>
