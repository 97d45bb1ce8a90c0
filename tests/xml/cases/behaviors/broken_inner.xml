<?xml version="1.0"?>
<!-- A behavior with mistakes of its own; composite_inner_errors.xml holds the expected errors,
     which name this file and its lines. -->
<behavior name="broken_inner" doc="Smooths, scales and monitors a value.">
  <input name="in" to="smooth.in"/>
  <output name="out" from="scale.out"/>
  <param name="alpha" to="smooth.alpha"/>
  <sensor id="extra" type="demo.ramp"/>
  <component id="smooth" type="demo.lowpass">
    <param name="alpha" value="2"/>
  </component>
  <component id="scale" type="demo.gian"/>
  <component id="monitor" type="demo.monitor"/>
  <component id="mix" type="demo.sum"/>
  <connect from="smooth.out" to="scale.in"/>
  <connect from="smooth.otu" to="monitor.value"/>
</behavior>
