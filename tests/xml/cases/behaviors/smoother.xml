<?xml version="1.0"?>
<!-- A valid behavior that cases include: a low-pass filter, then a gain. -->
<behavior name="smoother" doc="Low-pass filters a value, then scales it.">
  <input name="in" to="smooth.in" doc="Raw value"/>
  <output name="out" from="scale.out" doc="Smoothed, scaled value"/>
  <param name="alpha" to="smooth.alpha" default="0.2" doc="Smoothing factor"/>
  <param name="gain" to="scale.gain" doc="Scale factor"/>

  <component id="smooth" type="demo.lowpass"/>
  <component id="scale" type="demo.gain"/>
  <connect from="smooth.out" to="scale.in"/>
</behavior>
