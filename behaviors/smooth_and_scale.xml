<?xml version="1.0"?>
<!-- A behavior is a composite: a chain of filters that is itself a filter (thesis §3.1.1). -->
<behavior name="smooth_and_scale" doc="Low-pass filters a value, then scales it.">
  <input name="in" to="smooth.in" doc="Raw value"/>
  <output name="out" from="scale.out" doc="Smoothed, scaled value"/>
  <output name="smoothed" from="smooth.out" doc="Smoothed value before scaling"/>
  <param name="alpha" to="smooth.alpha" default="0.2" doc="Smoothing factor"/>
  <param name="gain" to="scale.gain" doc="Scale factor"/>

  <component id="smooth" type="demo.lowpass"/>
  <component id="scale" type="demo.gain">
    <param name="gain" value="2.0"/>
  </component>
  <connect from="smooth.out" to="scale.in"/>
</behavior>
